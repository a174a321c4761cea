// `rivulet sim`: runs the droplet simulation (DESIGN.md "Simulation model") over a frame range and
// writes per-frame points (CSV), checkpoints and a JSON summary; resumes from a checkpoint.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "cli/command.h"
#include "cli/sim_outputs.h"
#include "rivulet/core/atomic_file.h"
#include "rivulet/core/config.h"
#include "rivulet/core/error.h"
#include "rivulet/core/frames.h"
#include "rivulet/core/output_check.h"
#include "rivulet/core/progress.h"
#include "rivulet/io/map_loader.h"
#include "rivulet/sim/checkpoint.h"
#include "rivulet/sim/constants.h"
#include "rivulet/sim/sim_config.h"
#include "rivulet/sim/simulation.h"

namespace rivulet::cli {

namespace {

struct SimOptions {
  std::string config;
  std::vector<std::string> sets;
  std::string frames;
  std::string points;
  std::string checkpoint;
  int checkpoint_every = 1;
  std::string checkpoint_frames;  ///< --checkpoint-frames LIST: only after these frames
  std::string resume;
  SimOutputOptions outputs;  ///< --aov, --vdb, ... (cli/sim_outputs.h)
};

// Frames of a simulation: contiguous and ascending.
std::vector<int> sim_frames(const std::string& text) {
  std::vector<int> frames = core::parse_frame_list(text);
  if (frames.empty()) throw FrameError("--frames '" + text + "' names no frames");
  for (std::size_t i = 1; i < frames.size(); ++i) {
    if (frames[i] != frames[i - 1] + 1) {
      throw FrameError(fmt::format(
          "--frames '{}': a simulation needs contiguous ascending frames, got {} after {}", text,
          frames[i], frames[i - 1]));
    }
  }
  return frames;
}

// A map named by a config key, its path relative to the file that set the key.
sim::Map2D load_map_for(const std::string& key, const core::Config& config,
                        const std::string& path) {
  if (path.empty()) return {};
  const std::string file = config.path_from(key, path);
  sim::Map2D map = with_context(key, [&] { return io::load_map(file); });
  // An affinity map's first channel is an 8-bit code value (DESIGN.md "Simulation model" step 2):
  // a float map holds it as 0 to 1, so 50 is a mistake, not a very wet cell.
  if (key == "surface.affinity_map" && map.channels > 0) {
    float most = 0;
    for (std::size_t i = 0; i < map.values.size(); i += static_cast<std::size_t>(map.channels)) {
      most = std::max(most, map.values[i]);
    }
    if (most > 1.0f) {
      throw ValueError(fmt::format(
          "{}: map '{}' has values up to {} in its first channel; an affinity map holds 0 to 1 "
          "(its 8-bit code value over 255)",
          key, file, most));
    }
  }
  return map;
}

// The image maps a config names (docs/config.md "Maps"): key and path ("" when not set).
std::vector<std::pair<std::string, std::string>> map_paths(const sim::SimParams& params) {
  return {{"surface.affinity_map", params.surface.affinity_map},
          {"rain.emit_mask", params.rain.emit_mask},
          {"surface.run_mask", params.surface.run_mask},
          {"wind.flow_map", params.wind.flow_map}};
}

sim::SimMaps load_maps(const core::Config& config, const sim::SimParams& params) {
  sim::SimMaps maps;
  maps.affinity = load_map_for("surface.affinity_map", config, params.surface.affinity_map);
  maps.emit_mask = load_map_for("rain.emit_mask", config, params.rain.emit_mask);
  maps.run_mask = load_map_for("surface.run_mask", config, params.surface.run_mask);
  maps.flow = load_map_for("wind.flow_map", config, params.wind.flow_map);
  return maps;
}

// Continues from the checkpoint `path`, which must be of a frame before `first_frame`.
void resume(sim::Simulation& sim, const std::string& path, const std::string& hash,
            int first_frame) {
  with_context("--resume " + path, [&] {
    sim::SimState state = sim::read_checkpoint(path, hash);
    if (state.frame >= first_frame) {
      throw FrameError(
          fmt::format("checkpoint is of frame {}; --frames must start after it, not at {}",
                      state.frame, first_frame));
    }
    sim.restore(std::move(state));
  });
}

std::string points_csv(const sim::Simulation& sim) {
  fmt::memory_buffer out;
  fmt::format_to(std::back_inserter(out), "id,x_m,y_m,vx_m_s,vy_m_s,volume_ul,moving\n");
  for (const sim::Droplet& d : sim.drops()) {
    fmt::format_to(std::back_inserter(out), "{},{:.9f},{:.9f},{:.9f},{:.9f},{:.9f},{}\n", d.id,
                   d.x_m, d.y_m, d.vx_m_s, d.vy_m_s, d.volume_m3 * 1e9, d.moving ? 1 : 0);
  }
  return fmt::to_string(out);
}

// The resolved tree as JSON: plain scalars that read as numbers or booleans become those, strings
// (quoted, or of string keys) stay strings.
nlohmann::json yaml_to_json(const core::ConfigNode& node) {
  switch (node.type()) {
    case core::ConfigNode::Type::Map: {
      nlohmann::json j = nlohmann::json::object();
      for (const auto& entry : node.entries()) j[entry.key] = yaml_to_json(entry.value);
      return j;
    }
    case core::ConfigNode::Type::Sequence: {
      nlohmann::json j = nlohmann::json::array();
      for (const auto& item : node.items()) j.push_back(yaml_to_json(item));
      return j;
    }
    case core::ConfigNode::Type::Scalar: {
      const std::string& s = node.text();
      if (!node.plain()) return s;
      if (s == "true" || s == "false") return s == "true";
      if (const auto i = node.to_integer()) return *i;
      if (const auto v = node.to_double()) return *v;
      return s;
    }
    default:
      return nullptr;
  }
}

nlohmann::json frame_json(const sim::FrameStats& s) {
  constexpr double kUl = 1e9;
  return {{"frame", s.frame},
          {"drops", s.drops},
          {"moving", s.moving},
          {"drops_ul", s.drops_m3 * kUl},
          {"film_ul", s.film_m3 * kUl},
          {"coverage", s.coverage},
          {"emitted_count", s.budget.emitted_count},
          {"emitted_ul", s.budget.emitted_m3 * kUl},
          {"evaporated_ul", s.budget.evaporated_m3 * kUl},
          {"removed_ul", s.budget.removed_m3 * kUl}};
}

// -v: how long each phase took, on stderr.
class PhaseTimer {
 public:
  explicit PhaseTimer(bool on) : on_(on), last_(std::chrono::steady_clock::now()) {}
  void operator()(const char* phase) {
    const auto now = std::chrono::steady_clock::now();
    if (on_) {
      fmt::print(stderr, "rivulet sim: {} {:.3f} s\n", phase,
                 std::chrono::duration<double>(now - last_).count());
    }
    last_ = now;
  }

 private:
  bool on_;
  std::chrono::steady_clock::time_point last_;
};

// -v: what a frame holds, e.g. "frame 12: 340 drops (25 moving), 812.4 uL, coverage 0.061".
std::string frame_detail(const sim::FrameStats& s) {
  return fmt::format(
      "frame {}: {} drops ({} moving), {:.1f} uL in drops, {:.1f} uL of film, "
      "coverage {:.3f}",
      s.frame, s.drops, s.moving, s.drops_m3 * 1e9, s.film_m3 * 1e9, s.coverage);
}

// Simulates the frames before `first_output` that the state of that frame needs (from the
// config's first simulated frame, or the checkpoint's next), saying so: "preroll 1-1000".
void preroll(sim::Simulation& sim, int first_output, core::Progress& progress) {
  const std::int64_t from = sim.frame() + 1, to = first_output - 1;
  if (to < from) return;
  progress.note(fmt::format("preroll {}-{} ({} frames, {:.1f} s, before frame {})", from, to,
                            to - from + 1, (to - from + 1) / sim.params().time.fps, first_output));
  with_context(fmt::format("preroll frame {}-{}", from, to), [&] { sim.advance_to(to); });
}

void run_sim(const SimOptions& o, const CommonOptions& common) {
  PhaseTimer timer(common.verbosity > 0);
  core::Config config = core::Config::load_file(o.config);
  for (const std::string& s : o.sets) config.apply_set(s);
  timer("config loaded");
  const core::ResolvedConfig resolved = sim::sim_schema().resolve(config);
  timer("config resolved");
  const sim::SimParams params = sim::params_from_config(resolved, &config);
  timer("parameters read");
  const std::string hash = resolved.hash();
  timer("config hashed");

  const std::vector<int> frames = sim_frames(o.frames);
  if (frames.front() < params.time.start_frame) {
    throw FrameError(fmt::format("--frames starts at {}, before time.start_frame = {}",
                                 frames.front(), params.time.start_frame));
  }
  std::optional<core::FramePattern> points, checkpoint;
  if (!o.points.empty()) points = core::output_pattern("--points", o.points, frames.size());
  if (!o.checkpoint.empty()) {
    checkpoint = core::output_pattern("--checkpoint", o.checkpoint, frames.size());
  }
  std::vector<int> checkpoint_frames;
  if (!o.checkpoint_frames.empty()) checkpoint_frames = core::parse_frame_list(o.checkpoint_frames);
  if (o.checkpoint_every < 1) {
    throw UsageError(fmt::format("--checkpoint-every {} must be at least 1", o.checkpoint_every));
  }
  SimOutputContext output_context = output_context_of(params);
  output_context.config_hash = hash;
  output_context.command_line = common.command_line;
  SimOutputs outputs(o.outputs, std::move(output_context), frames);

  core::RunFiles files;
  files.input("--config", o.config).input("--resume", o.resume);
  for (const auto& [key, path] : map_paths(params)) files.input(key, config.path_from(key, path));
  if (points) files.output("--points", *points, frames);
  if (checkpoint) files.output("--checkpoint", *checkpoint, frames);
  outputs.add_outputs(files, frames);
  files.output("--json", common.json_path);
  files.check({o.outputs.no_clobber});

  sim::Simulation sim(params, load_maps(config, params));
  if (!o.resume.empty()) resume(sim, o.resume, hash, frames.front());

  nlohmann::json summary = {
      {"command", "sim"}, {"config_hash", hash}, {"frames", nlohmann::json::array()}};
  if (!common.json_path.empty()) summary["config"] = yaml_to_json(resolved.tree());
  timer("set up");
  core::Progress progress("frame", static_cast<int>(frames.size()), common.quiet);
  progress.set_command("sim");
  preroll(sim, frames.front(), progress);
  timer("preroll");
  for (std::size_t k = 0; k < frames.size(); ++k) {
    const int frame = frames[k];
    const auto start = std::chrono::steady_clock::now();
    with_context(fmt::format("frame {}", frame), [&] {
      sim.advance_to(frame);
      if (points) core::write_file_atomically(points->expand(frame), points_csv(sim));
      outputs.write_frame(sim, frame);
      const bool last = k + 1 == frames.size();
      const bool wanted =
          checkpoint_frames.empty()
              ? last || frame % o.checkpoint_every == 0
              : std::count(checkpoint_frames.begin(), checkpoint_frames.end(), frame) > 0;
      if (checkpoint && wanted) {
        sim::write_checkpoint(checkpoint->expand(frame), sim.snapshot(), hash);
      }
    });
    const sim::FrameStats stats = sim.stats();
    summary["frames"].push_back(frame_json(stats));
    if (common.verbosity > 0) progress.note(frame_detail(stats));
    std::string path = outputs.frame_path(frame);
    if (path.empty() && points) path = points->expand(frame);
    if (path.empty() && checkpoint) path = checkpoint->expand(frame);
    progress.frame_done(
        frame, path,
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  progress.finish();
  timer("simulated");
  if (outputs.any()) summary["outputs"] = outputs.summary();
  write_json_summary(common, summary);
}

void setup_sim(CLI::App& app, CommonOptions& common) {
  auto options = std::make_shared<SimOptions>();
  CLI::App* cmd = app.add_subcommand("sim",
                                     "Simulate droplets on a pane (writes points, "
                                     "checkpoints, a JSON summary)");
  cmd->add_option("--config", options->config, "Simulation config (YAML)")->required();
  cmd->add_option("--set", options->sets, "Override a config key: key.sub=value (repeatable)");
  cmd->add_option("--frames", options->frames, "Frames to write, e.g. 1-240 (contiguous)")
      ->required();
  cmd->add_option("--points", options->points,
                  "Per-frame drop points CSV pattern, e.g. drops.####.csv");
  cmd->add_option("--checkpoint", options->checkpoint,
                  "Checkpoint pattern, e.g. state.####.ckpt (after every frame, or every N)");
  cmd->add_option("--checkpoint-every", options->checkpoint_every,
                  "Write a checkpoint every N frames (and after the last)");
  cmd->add_option("--checkpoint-frames", options->checkpoint_frames,
                  "Write checkpoints after these frames only (a frame list, e.g. 8,16,24)");
  cmd->add_option("--resume", options->resume, "Continue from a checkpoint file");
  add_sim_output_options(*cmd, options->outputs);
  cmd->callback([options, &common] { run_sim(*options, common); });
}

}  // namespace

RIVULET_COMMAND("sim", setup_sim);

}  // namespace rivulet::cli
