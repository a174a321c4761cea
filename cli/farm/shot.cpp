// The shot YAML of `rivulet farm`: its schema, its loading through core::Config, and the checks
// made before a job folder is written (docs/farm.md "Shot keys").
#include "cli/farm/shot.h"

#include <algorithm>
#include <filesystem>

#include <fmt/format.h>

#include "rivulet/core/config.h"
#include "rivulet/core/error.h"
#include "rivulet/core/frames.h"
#include "rivulet/sim/sim_config.h"

namespace rivulet::cli::farm {
namespace {

namespace fs = std::filesystem;

const core::Schema& shot_schema() {
  static const core::Schema schema = [] {
    core::Schema s;
    s.string("shot.name", "shot", {}, "name in job names and output file names")
        .optional_string("shot.frames", "frames of the shot, contiguous (1001-1048)")
        .optional_string("sim.config", "the simulation config (YAML), relative to this file")
        .string("outputs.folder", "render", {}, "folder of aov/, vdb/, comp/ and review/")
        .string("outputs.resolution", "", {}, "AOV resolution WxH (empty: the sim's default)")
        .number("outputs.voxel_mm", 0.25, 0.02, 100, "VDB voxel size")
        .string("outputs.compression", "zip", {"zip", "zips", "piz", "rle", "none"},
                "AOV compression")
        .boolean("outputs.vdb", true, "write the VDB level sets")
        .optional_string("plate.path", "plate sequence (plate.####.exr)")
        .optional_string("plate.colorspace", "colour space of the plate")
        .string("plate.missing_frames", "error", {"error", "black", "hold"},
                "a plate frame that is missing")
        .string("comp.mode", "refract", {"distort", "refract", "raytrace"}, "drop optics")
        .integer("comp.trails", 1, 1, 1000, "frames blended into trails (1: off)")
        .number("comp.trail_alpha", 0.07, 0, 1, "blending factor of the trails")
        .number("comp.plate_distance_m", 10.0, 1e-6, 1e9, "distance of the scene behind the glass")
        .string("comp.out_colorspace", "", {}, "colour space of the comp (empty: working space)")
        .string("comp.fit", "", {"", "width", "height", "stretch"}, "fit a pane of another aspect")
        .string("comp.layers", "", {}, "extra layers: drops,trails,stmap")
        .boolean("review.enabled", true, "make review images after the comp")
        .string("review.display", "", {}, "OCIO display (empty: the config's first)")
        .string("review.view", "", {}, "OCIO view (empty: the display's first)")
        .boolean("review.contact_sheet", true, "a contact sheet of the review frames")
        .boolean("review.movie", true, "an H.264 movie of the review frames")
        .integer("farm.chunk", 8, 1, 100000, "frames per array task")
        .integer("farm.retries", 3, 1, 100, "attempts of a task inside its script")
        .integer("farm.throttle", 0, 0, 100000, "array tasks of a stage at once (0: no limit)")
        .string("farm.partition", "", {}, "sbatch --partition")
        .string("farm.account", "", {}, "sbatch --account")
        .string("farm.time", "", {}, "sbatch --time")
        .string("farm.mem", "", {}, "sbatch --mem")
        .integer("farm.cpus_per_task", 0, 0, 4096, "sbatch --cpus-per-task (0: default)");
    return s;
  }();
  return schema;
}

std::string required(const core::ResolvedConfig& r, const std::string& file,
                     const std::string& key) {
  if (!r.has(key) || r.string(key).empty()) {
    throw ConfigError(fmt::format("{}: missing key '{}'", file, key));
  }
  return r.string(key);
}

std::string absolute_path(const core::Config& config, const std::string& key,
                          const std::string& value) {
  return fs::absolute(config.path_from(key, value)).lexically_normal().string();
}

void read_frames(Shot& shot, const core::Config& config, const core::ResolvedConfig& r) {
  const std::string text = required(r, shot.file, "shot.frames");
  const std::string where = config.location("shot.frames").str();
  const std::vector<int> frames =
      with_context(where + ": shot.frames", [&] { return core::parse_frame_list(text); });
  for (std::size_t i = 1; i < frames.size(); ++i) {
    if (frames[i] != frames[i - 1] + 1) {
      throw ConfigError(
          fmt::format("{}: shot.frames = {}: a shot needs contiguous ascending "
                      "frames, got {} after {}",
                      where, text, frames[i], frames[i - 1]));
    }
  }
  if (frames.empty()) throw ConfigError(fmt::format("{}: shot.frames names no frames", where));
  shot.first_frame = frames.front();
  shot.last_frame = frames.back();
}

// The sim config is resolved here too, so that its own bad keys stop the submission.
void read_sim(Shot& shot, const core::Config& config, const core::ResolvedConfig& r) {
  shot.sim_config = absolute_path(config, "sim.config", required(r, shot.file, "sim.config"));
  if (!fs::is_regular_file(shot.sim_config)) {
    throw IoError(fmt::format("{}: sim.config: no such file '{}'",
                              config.location("sim.config").str(), shot.sim_config));
  }
  const core::Config sim_config = core::Config::load_file(shot.sim_config);
  const core::ResolvedConfig resolved = sim::sim_schema().resolve(sim_config);
  shot.sim_config_hash = resolved.hash();
  const long long start_frame = resolved.integer("time.start_frame");
  if (shot.first_frame < start_frame) {
    throw ConfigError(fmt::format(
        "{}: shot.frames starts at {}, before the sim's "
        "time.start_frame = {} ({})",
        config.location("shot.frames").str(), shot.first_frame, start_frame, shot.sim_config));
  }
}

// Every frame of the shot must be on disk, unless missing frames are allowed.
void check_plate(const Shot& shot, const core::Config& config) {
  const core::FramePattern plate = core::FramePattern::parse(shot.plate);
  if (!plate.has_token()) {
    if (!fs::is_regular_file(shot.plate)) {
      throw IoError(fmt::format("{}: plate.path: no such file '{}'",
                                config.location("plate.path").str(), shot.plate));
    }
    return;
  }
  if (shot.missing_frames != "error") return;
  const std::vector<int> on_disk = plate.frames_on_disk();
  std::vector<int> missing;
  for (const int f : shot.frames()) {
    if (!std::binary_search(on_disk.begin(), on_disk.end(), f)) missing.push_back(f);
  }
  if (missing.empty()) return;
  const std::string have =
      on_disk.empty() ? "none" : fmt::format("{}-{}", on_disk.front(), on_disk.back());
  throw FrameError(fmt::format(
      "{}: plate.path '{}' does not cover the shot's frames {}-{}: {} of them missing (first "
      "{}); frames on disk: {} (set plate.missing_frames to black or hold to allow it)",
      config.location("plate.path").str(), shot.plate, shot.first_frame, shot.last_frame,
      missing.size(), missing.front(), have));
}

}  // namespace

std::vector<int> Shot::frames() const {
  std::vector<int> f;
  for (int i = first_frame; i <= last_frame; ++i) f.push_back(i);
  return f;
}

std::string Shot::aov_pattern() const {
  return fmt::format("{}/aov/{}.####.exr", output_dir, name);
}
std::string Shot::vdb_pattern() const {
  return fmt::format("{}/vdb/{}.####.vdb", output_dir, name);
}
std::string Shot::comp_pattern() const {
  return fmt::format("{}/comp/{}.####.exr", output_dir, name);
}
std::string Shot::review_pattern() const {
  return fmt::format("{}/review/{}.####.png", output_dir, name);
}
std::string Shot::contact_sheet_path() const {
  return fmt::format("{}/review/{}.contact.png", output_dir, name);
}
std::string Shot::movie_path() const {
  return fmt::format("{}/review/{}.mp4", output_dir, name);
}

Shot load_shot(const std::string& path, const std::vector<std::string>& sets) {
  core::Config config = core::Config::load_file(path);
  for (const std::string& s : sets) config.apply_set(s);
  const core::ResolvedConfig r = shot_schema().resolve(config);
  Shot shot;
  shot.file = path;
  shot.name = r.string("shot.name");
  if (shot.name.empty() || shot.name.find_first_of("/ \t#%@") != std::string::npos) {
    throw ConfigError(
        fmt::format("{}: shot.name = '{}': expected a name without spaces, '/' or "
                    "frame tokens",
                    config.location("shot.name").str(), shot.name));
  }
  read_frames(shot, config, r);
  read_sim(shot, config, r);
  shot.output_dir = absolute_path(config, "outputs.folder", r.string("outputs.folder"));
  shot.resolution = r.string("outputs.resolution");
  shot.voxel_mm = r.number("outputs.voxel_mm");
  shot.compression = r.string("outputs.compression");
  shot.vdb = r.boolean("outputs.vdb");
  shot.plate = absolute_path(config, "plate.path", required(r, path, "plate.path"));
  shot.plate_colorspace = required(r, path, "plate.colorspace");
  shot.missing_frames = r.string("plate.missing_frames");
  shot.mode = r.string("comp.mode");
  if (shot.mode == "raytrace" && !shot.vdb) {
    throw ConfigError(fmt::format("{}: comp.mode = raytrace needs the VDBs (outputs.vdb: true)",
                                  config.location("comp.mode").str()));
  }
  shot.trails = static_cast<int>(r.integer("comp.trails"));
  shot.trail_alpha = r.number("comp.trail_alpha");
  shot.plate_distance_m = r.number("comp.plate_distance_m");
  shot.out_colorspace = r.string("comp.out_colorspace");
  shot.fit = r.string("comp.fit");
  shot.layers = r.string("comp.layers");
  shot.review = r.boolean("review.enabled");
  shot.display = r.string("review.display");
  shot.view = r.string("review.view");
  shot.contact_sheet = r.boolean("review.contact_sheet");
  shot.movie = r.boolean("review.movie");
  shot.chunk = static_cast<int>(r.integer("farm.chunk"));
  SchedulerOptions& s = shot.scheduler;
  s.retries = static_cast<int>(r.integer("farm.retries"));
  s.throttle = static_cast<int>(r.integer("farm.throttle"));
  s.partition = r.string("farm.partition");
  s.account = r.string("farm.account");
  s.time = r.string("farm.time");
  s.mem = r.string("farm.mem");
  s.cpus_per_task = static_cast<int>(r.integer("farm.cpus_per_task"));
  check_plate(shot, config);
  return shot;
}

}  // namespace rivulet::cli::farm
