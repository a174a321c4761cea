// A shot as stages of tasks, the batch scripts that run them, and the job folder
// (docs/farm.md "The job graph", "The job folder").
#include "cli/farm/job_graph.h"

#include <filesystem>

#include <fmt/format.h>

#include "cli/child_process.h"
#include "rivulet/core/atomic_file.h"
#include "rivulet/core/error.h"
#include "rivulet/core/frames.h"

namespace rivulet::cli::farm {
namespace {

namespace fs = std::filesystem;

std::string range(int first, int last) {
  return first == last ? std::to_string(first) : fmt::format("{}-{}", first, last);
}

std::string checkpoint_pattern(const Manifest& m) {
  return fmt::format("{}/checkpoints/{}.####.ckpt", m.job_dir, m.shot_name);
}

std::string log_path(const Manifest& m, const std::string& stage, int index) {
  return fmt::format("{}/logs/{}.{}.log", m.job_dir, stage, index);
}

Task make_task(const Manifest& m, const std::string& stage, int index, int first, int last) {
  Task t;
  t.id = fmt::format("{}.{}", stage, index);
  t.index = index;
  t.first_frame = first;
  t.last_frame = last;
  t.log = log_path(m, stage, index);
  t.command = {m.rivulet};
  return t;
}

void add_threads(const Shot& shot, Task& t) {
  if (shot.scheduler.cpus_per_task > 0) {
    t.command.insert(t.command.end(), {"--threads", std::to_string(shot.scheduler.cpus_per_task)});
  }
}

// The chunks' first frames, in order.
std::vector<int> chunk_starts(const Shot& shot) {
  std::vector<int> starts;
  for (int f = shot.first_frame; f <= shot.last_frame; f += shot.chunk) starts.push_back(f);
  return starts;
}

Stage sim_stage(const Shot& shot, const Manifest& m) {
  Stage s{"sim", {}, m.job_dir + "/scripts/sim.sh", {}};
  Task t = make_task(m, "sim", 0, shot.first_frame, shot.last_frame);
  // A checkpoint after the frame before each chunk but the first; one chunk: after the last.
  std::vector<int> at;
  const std::vector<int> starts = chunk_starts(shot);
  for (std::size_t k = 1; k < starts.size(); ++k) at.push_back(starts[k] - 1);
  if (at.empty()) at.push_back(shot.last_frame);
  std::string list;
  for (const int f : at) list += (list.empty() ? "" : ",") + std::to_string(f);
  const core::FramePattern ckpt = core::FramePattern::parse(checkpoint_pattern(m));
  t.command.insert(t.command.end(), {"sim", "--config", shot.sim_config, "--frames",
                                     range(shot.first_frame, shot.last_frame), "--checkpoint",
                                     ckpt.text(), "--checkpoint-frames", list});
  add_threads(shot, t);
  for (const int f : at) t.outputs.push_back({ckpt.expand(f), "checkpoint", f});
  s.tasks.push_back(std::move(t));
  return s;
}

Stage outputs_stage(const Shot& shot, const Manifest& m) {
  Stage s{"outputs", {"sim"}, m.job_dir + "/scripts/outputs.sh", {}};
  const core::FramePattern aov = core::FramePattern::parse(shot.aov_pattern());
  const core::FramePattern vdb = core::FramePattern::parse(shot.vdb_pattern());
  const core::FramePattern ckpt = core::FramePattern::parse(checkpoint_pattern(m));
  const std::vector<int> starts = chunk_starts(shot);
  for (std::size_t k = 0; k < starts.size(); ++k) {
    const int first = starts[k], last = std::min(first + shot.chunk - 1, shot.last_frame);
    Task t = make_task(m, "outputs", static_cast<int>(k), first, last);
    t.command.insert(t.command.end(),
                     {"sim", "--config", shot.sim_config, "--frames", range(first, last)});
    if (k > 0) t.command.insert(t.command.end(), {"--resume", ckpt.expand(first - 1)});
    t.command.insert(t.command.end(), {"--aov", aov.text(), "--compression", shot.compression});
    if (!shot.resolution.empty())
      t.command.insert(t.command.end(), {"--resolution", shot.resolution});
    if (shot.vdb) {
      t.command.insert(t.command.end(),
                       {"--vdb", vdb.text(), "--voxel-mm", fmt::format("{}", shot.voxel_mm)});
    }
    add_threads(shot, t);
    for (int f = first; f <= last; ++f) {
      t.outputs.push_back({aov.expand(f), "aov", f});
      if (shot.vdb) t.outputs.push_back({vdb.expand(f), "vdb", f});
    }
    s.tasks.push_back(std::move(t));
  }
  return s;
}

Stage comp_stage(const Shot& shot, const Manifest& m) {
  // Trails read the AOVs of earlier frames, so every chunk waits for every outputs task.
  Stage s{"comp", {"outputs"}, m.job_dir + "/scripts/comp.sh", {}};
  const core::FramePattern out = core::FramePattern::parse(shot.comp_pattern());
  const std::vector<int> starts = chunk_starts(shot);
  for (std::size_t k = 0; k < starts.size(); ++k) {
    const int first = starts[k], last = std::min(first + shot.chunk - 1, shot.last_frame);
    Task t = make_task(m, "comp", static_cast<int>(k), first, last);
    t.command.insert(t.command.end(), {"comp",
                                       "--plate",
                                       shot.plate,
                                       "--plate-colorspace",
                                       shot.plate_colorspace,
                                       "--missing-frames",
                                       shot.missing_frames,
                                       "--aov",
                                       shot.aov_pattern(),
                                       "--mode",
                                       shot.mode,
                                       "--out",
                                       out.text(),
                                       "--frames",
                                       range(first, last),
                                       "--trails",
                                       std::to_string(shot.trails),
                                       "--trail-alpha",
                                       fmt::format("{}", shot.trail_alpha),
                                       "--plate-distance-m",
                                       fmt::format("{}", shot.plate_distance_m)});
    if (shot.mode == "raytrace") t.command.insert(t.command.end(), {"--vdb", shot.vdb_pattern()});
    if (!shot.out_colorspace.empty()) {
      t.command.insert(t.command.end(), {"--out-colorspace", shot.out_colorspace});
    }
    if (!shot.fit.empty()) t.command.insert(t.command.end(), {"--fit", shot.fit});
    if (!shot.layers.empty()) t.command.insert(t.command.end(), {"--layers", shot.layers});
    add_threads(shot, t);
    for (int f = first; f <= last; ++f) t.outputs.push_back({out.expand(f), "image", f});
    s.tasks.push_back(std::move(t));
  }
  return s;
}

Stage review_stage(const Shot& shot, const Manifest& m) {
  Stage s{"review", {"comp"}, m.job_dir + "/scripts/review.sh", {}};
  Task t = make_task(m, "review", 0, shot.first_frame, shot.last_frame);
  const core::FramePattern out = core::FramePattern::parse(shot.review_pattern());
  t.command.insert(
      t.command.end(),
      {"review", "--in", shot.comp_pattern(), "--frames", range(shot.first_frame, shot.last_frame),
       "--in-colorspace", shot.out_colorspace.empty() ? "scene_linear" : shot.out_colorspace,
       "--out", out.text()});
  if (!shot.display.empty()) t.command.insert(t.command.end(), {"--display", shot.display});
  if (!shot.view.empty()) t.command.insert(t.command.end(), {"--view", shot.view});
  for (int f = shot.first_frame; f <= shot.last_frame; ++f) {
    t.outputs.push_back({out.expand(f), "image", f});
  }
  if (shot.contact_sheet) {
    t.command.insert(t.command.end(), {"--contact-sheet", shot.contact_sheet_path()});
    t.outputs.push_back({shot.contact_sheet_path(), "image", shot.last_frame});
  }
  if (shot.movie) {
    t.command.insert(t.command.end(), {"--movie", shot.movie_path()});
    t.outputs.push_back({shot.movie_path(), "movie", shot.last_frame});
  }
  add_threads(shot, t);
  s.tasks.push_back(std::move(t));
  return s;
}

std::string sbatch_lines(const Manifest& m, const Stage& stage) {
  const SchedulerOptions& o = m.scheduler;
  std::string text = fmt::format("#SBATCH --job-name={}.{}\n", m.shot_name, stage.name);
  text += fmt::format("#SBATCH --output={}/logs/{}.%a.log\n", m.job_dir, stage.name);
  text += "#SBATCH --open-mode=append\n";
  if (!o.partition.empty()) text += fmt::format("#SBATCH --partition={}\n", o.partition);
  if (!o.account.empty()) text += fmt::format("#SBATCH --account={}\n", o.account);
  if (!o.time.empty()) text += fmt::format("#SBATCH --time={}\n", o.time);
  if (!o.mem.empty()) text += fmt::format("#SBATCH --mem={}\n", o.mem);
  if (o.cpus_per_task > 0) text += fmt::format("#SBATCH --cpus-per-task={}\n", o.cpus_per_task);
  return text;
}

}  // namespace

Manifest make_job_graph(const Shot& shot, const std::string& job_dir, const std::string& rivulet) {
  Manifest m;
  m.job_dir = fs::absolute(job_dir).lexically_normal().string();
  while (m.job_dir.size() > 1 && m.job_dir.back() == '/') m.job_dir.pop_back();
  m.rivulet = rivulet;
  m.shot_name = shot.name;
  m.shot_file = fs::absolute(shot.file).lexically_normal().string();
  m.config_hash = shot.sim_config_hash;
  m.first_frame = shot.first_frame;
  m.last_frame = shot.last_frame;
  m.chunk = shot.chunk;
  m.scheduler = shot.scheduler;
  m.stages = {sim_stage(shot, m), outputs_stage(shot, m), comp_stage(shot, m)};
  if (shot.review) m.stages.push_back(review_stage(shot, m));
  return m;
}

std::string describe_job_graph(const Manifest& m) {
  std::string text =
      fmt::format("shot {} ({}): frames {}-{} ({}), chunks of {}, job folder {}\n", m.shot_name,
                  m.shot_file, m.first_frame, m.last_frame, m.frame_count(), m.chunk, m.job_dir);
  for (std::size_t i = 0; i < m.stages.size(); ++i) {
    const Stage& s = m.stages[i];
    text += fmt::format(
        "{}. {}: {} task{}{}\n", i + 1, s.name, s.tasks.size(), s.tasks.size() == 1 ? "" : "s",
        s.after.empty() ? "" : fmt::format(", after {} (afterok)", fmt::join(s.after, ", ")));
    for (const Task& t : s.tasks) {
      text += fmt::format("   {:<12} frames {:<11} {}\n", t.id, range(t.first_frame, t.last_frame),
                          shell_quote(t.command));
    }
  }
  return text;
}

std::string stage_script(const Manifest& m, const Stage& stage) {
  const std::string runner = shell_quote({m.rivulet, "farm", "task", m.job_dir});
  return fmt::format(
      "#!/bin/bash\n"
      "# rivulet farm: the {stage} stage of shot {shot}, {n} task(s). The task index is Slurm's\n"
      "# array index, or RIVULET_FARM_TASK_INDEX under another scheduler (docs/farm.md).\n"
      "{sbatch}"
      "set -u\n"
      "index=${{SLURM_ARRAY_TASK_ID:-${{RIVULET_FARM_TASK_INDEX:?"
      "set SLURM_ARRAY_TASK_ID or RIVULET_FARM_TASK_INDEX}}}}\n"
      "task={stage}.$index\n"
      "retries={retries}\n"
      "for attempt in $(seq 1 \"$retries\"); do\n"
      "  echo \"rivulet farm: task $task attempt $attempt/$retries on $(hostname) at "
      "$(date -u +%Y-%m-%dT%H:%M:%SZ)\"\n"
      "  if {runner} \"$task\"; then\n"
      "    echo \"rivulet farm: task $task done\"\n"
      "    exit 0\n"
      "  fi\n"
      "done\n"
      "echo \"rivulet farm: task $task failed after $retries attempts\"\n"
      "exit 1\n",
      fmt::arg("stage", stage.name), fmt::arg("shot", m.shot_name),
      fmt::arg("n", stage.tasks.size()), fmt::arg("sbatch", sbatch_lines(m, stage)),
      fmt::arg("retries", m.scheduler.retries), fmt::arg("runner", runner));
}

void write_job_folder(const Manifest& m) {
  const std::string manifest_file = manifest_path(m.job_dir);
  if (fs::exists(manifest_file)) {
    const Manifest old = read_manifest(m.job_dir);
    if (old.shot_file != m.shot_file || old.shot_name != m.shot_name) {
      throw IoError(
          fmt::format("{} is the job folder of shot {} ({}); use another --job-dir "
                      "for {}",
                      m.job_dir, old.shot_name, old.shot_file, m.shot_file));
    }
  }
  std::error_code ec;
  for (const char* sub : {"scripts", "logs", "checkpoints"}) {
    fs::create_directories(fs::path(m.job_dir) / sub, ec);
    if (ec) {
      throw IoError(fmt::format("cannot create {}/{}: {}", m.job_dir, sub, ec.message()));
    }
  }
  for (const Stage& s : m.stages) {
    for (const Task& t : s.tasks) {
      for (const TaskOutput& o : t.outputs) {
        fs::create_directories(fs::path(o.path).parent_path(), ec);
        if (ec) {
          throw IoError(
              fmt::format("cannot create the output folder of {}: {}", o.path, ec.message()));
        }
      }
    }
    core::write_file_atomically(s.script, stage_script(m, s));
    fs::permissions(s.script, fs::perms::owner_exec | fs::perms::group_exec, fs::perm_options::add,
                    ec);
  }
  core::write_file_atomically(manifest_file, to_json(m).dump(2) + "\n");
}

}  // namespace rivulet::cli::farm
