/// @file shot.h
/// @brief A shot for `rivulet farm` (docs/farm.md "Shot keys"): the simulation config, the frames,
/// the outputs (resolution, voxel size, folders), the plate and comp options, the review
/// display/view and the farm defaults, read from YAML through the project's config loader and
/// checked there (file:line:column, nearest key), before anything is written or submitted.
#pragma once

#include <string>
#include <vector>

namespace rivulet::cli::farm {

/// Options passed to the scheduler (Slurm's sbatch options of the same names).
struct SchedulerOptions {
  std::string partition, account, time, mem;
  int cpus_per_task = 0;  ///< 0: the scheduler's default
  int throttle = 0;       ///< most array tasks of a stage at once (0: no limit)
  int retries = 3;        ///< attempts of a task inside its script
};

struct Shot {
  std::string file;  ///< the shot YAML as given
  std::string name;  ///< used in job names and output file names
  int first_frame = 0, last_frame = 0;
  int chunk = 8;  ///< frames per array task
  // simulation and its outputs
  std::string sim_config;  ///< path, relative to the working folder
  std::string sim_config_hash;
  std::string output_dir;  ///< the shot's outputs (aov/, vdb/, comp/, review/)
  std::string resolution;  ///< WxH, empty: the sim's default
  double voxel_mm = 0.25;
  std::string compression = "zip";
  bool vdb = true;
  // comp
  std::string plate, plate_colorspace, missing_frames = "error";
  std::string mode = "refract";
  int trails = 1;
  double trail_alpha = 0.07;
  double plate_distance_m = 10.0;
  std::string out_colorspace, fit, layers;
  // review
  bool review = true;
  std::string display, view;
  bool contact_sheet = true, movie = true;
  SchedulerOptions scheduler;

  std::vector<int> frames() const;
  std::string aov_pattern() const;   ///< OUT/aov/NAME.####.exr
  std::string vdb_pattern() const;   ///< OUT/vdb/NAME.####.vdb
  std::string comp_pattern() const;  ///< OUT/comp/NAME.####.exr
  std::string review_pattern() const;
  std::string contact_sheet_path() const;
  std::string movie_path() const;
};

/// Loads and checks `path` with `--set` overrides. Throws ConfigError (file:line:column and the
/// key) for a bad key or value, IoError for a missing sim config or plate, FrameError for a plate
/// range that does not cover the shot's frames.
Shot load_shot(const std::string& path, const std::vector<std::string>& sets = {});

}  // namespace rivulet::cli::farm
