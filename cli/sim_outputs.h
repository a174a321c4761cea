/// @file sim_outputs.h
/// @brief The per-frame outputs of `rivulet sim` (DESIGN.md "Per-frame outputs"): the options,
/// their checks before the simulation starts (patterns, resolution, voxel size; the paths go
/// through the command's one output check, core/output_check.h), and writing one frame's files
/// from the simulation state.
///
/// Extending: a new output adds its fields to SimOutputOptions, its flags in
/// add_sim_output_options, its checks in the SimOutputs constructor, its files in add_outputs and
/// its writer call in SimOutputs::write_frame.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "rivulet/core/frames.h"
#include "rivulet/core/output_check.h"
#include "rivulet/field/aov_frame.h"
#include "rivulet/io/aov_writer.h"
#include "rivulet/io/vdb_writer.h"
#include "rivulet/sim/droplet.h"
#include "rivulet/sim/params.h"
#include "rivulet/sim/simulation.h"
#include "rivulet/sim/surface_grid.h"

namespace rivulet::cli {

struct SimOutputOptions {
  // AOV EXRs
  std::string aov;                  ///< --aov pattern, e.g. out/drops.####.exr
  std::string resolution;           ///< --resolution WxH (default: 1024 wide, the pane's aspect)
  std::string compression = "zip";  ///< --compression zip|zips|piz|rle|none
  // VDB level sets
  std::string vdb;                 ///< --vdb pattern, e.g. out/drops.####.vdb
  std::optional<double> voxel_mm;  ///< --voxel-mm (not given: 0.25)
  bool vdb_velocity = false;       ///< --vdb-velocity: also the velocity grid
  bool vdb_points = false;         ///< --vdb-points: also the drops as OpenVDB points
  std::string vdb_names;           ///< --vdb-names rivulet|houdini ("": rivulet)
  // shared by every output
  bool no_clobber = false;  ///< --no-clobber: refuse to overwrite existing outputs
};

/// Adds --aov, --resolution, --compression, --vdb, --voxel-mm, --vdb-velocity, --vdb-points,
/// --vdb-names, --no-clobber to `cmd`.
void add_sim_output_options(CLI::App& cmd, SimOutputOptions& options);

/// What the writers need to know about the pane and the run (from the sim's params).
struct SimOutputContext {
  double pane_width_m = 0, pane_height_m = 0;
  sim::DropsSide drops_side = sim::DropsSide::Far;
  double glass_thickness_m = 0;
  double fps = 24;
  std::string config_hash;
  std::string command_line;
};

/// The pane part of a context, from the simulation's parameters.
SimOutputContext output_context_of(const sim::SimParams& params);

class SimOutputs {
 public:
  /// Checks the options of the outputs of `frames` (patterns, resolution, voxel size): throws
  /// UsageError or OutputError naming the option.
  SimOutputs(SimOutputOptions options, SimOutputContext context, const std::vector<int>& frames);

  /// Lists the files written for `frames` (--aov, --vdb) for the command's output check.
  void add_outputs(core::RunFiles& files, const std::vector<int>& frames) const;

  bool any() const { return aov_.has_value() || vdb_.has_value(); }
  /// Writes the outputs of `frame` from the drops, the surface grid (affinity) and the film,
  /// close drops joined at `merge_blend` (surface.merge_blend).
  void write_frame(const std::vector<sim::Droplet>& drops, const sim::SurfaceGrid& grid,
                   const sim::FilmLayer& film, double merge_blend, int frame);
  /// Same, from the simulation's current state.
  void write_frame(const sim::Simulation& sim, int frame) {
    write_frame(sim.drops(), sim.grid(), sim.film(), sim.params().surface.merge_blend, frame);
  }
  /// The first file written for `frame` (the AOV, else the VDB), or "" when none is.
  std::string frame_path(int frame) const;
  /// {"aov": pattern, "resolution": [w, h], "compression": name, "vdb": pattern, "voxelMm",
  /// "vdbVelocity", "vdbPoints"} for the --json summary.
  nlohmann::json summary() const;
  int width() const { return width_; }
  int height() const { return height_; }

 private:
  SimOutputOptions options_;
  SimOutputContext context_;
  std::optional<core::FramePattern> aov_;
  int width_ = 0, height_ = 0;
  io::AovCompression compression_ = io::AovCompression::Zip;
  field::AovFrame planes_;  ///< reused from frame to frame
  std::optional<core::FramePattern> vdb_;
  io::VdbOptions vdb_options_;

  void setup_vdb(const std::vector<int>& frames);
  io::AovHeader header_of(int frame) const;
};

/// Parses "2048x1152". Throws UsageError naming `option` and the text.
std::pair<int, int> parse_resolution(const std::string& option, const std::string& text);

}  // namespace rivulet::cli
