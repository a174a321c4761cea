// `rivulet farm task`: run one task's command and check what it wrote (see task_runner.h).
#include "cli/farm/task_runner.h"

#include <chrono>
#include <cstdio>
#include <filesystem>

#include <fmt/format.h>

#include "cli/child_process.h"
#include "cli/farm/output_check.h"
#include "rivulet/core/error.h"

namespace rivulet::cli::farm {
namespace {

namespace fs = std::filesystem;

std::string stage_of(const std::string& id) {
  return id.substr(0, id.find('.'));
}

// What an earlier attempt that was killed left: the atomic writer's temporary files
// (".<name>.rivulet-tmp-*", core/atomic_file.h) beside each output of the task.
void remove_stale_temporaries(const Task& task) {
  for (const TaskOutput& o : task.outputs) {
    const fs::path p(o.path);
    const std::string prefix = "." + p.stem().string() + ".rivulet-tmp-";
    std::error_code ec;
    for (fs::directory_iterator it(p.parent_path(), ec), end; !ec && it != end; it.increment(ec)) {
      if (it->path().filename().string().rfind(prefix, 0) == 0) fs::remove(it->path(), ec);
    }
  }
}

}  // namespace

void run_task(const Manifest& m, const std::string& id) {
  const Task& task = m.task(id);
  const std::string stage = stage_of(id);
  fmt::print("rivulet farm: task {}: {}\n", id, shell_quote(task.command));
  std::fflush(stdout);
  remove_stale_temporaries(task);
  auto previous = fs::file_time_type::clock::now();
  const int status = run_child(task.command.at(0), task.command);
  if (status != 0) {
    throw Error(fmt::format("task {}: the command exited with status {}", id, status));
  }
  // Outputs are in frame order; a frame's line comes after the last of its files is checked.
  for (std::size_t i = 0; i < task.outputs.size(); ++i) {
    const TaskOutput& o = task.outputs[i];
    const std::string problem = output_problem(o, m.config_hash);
    if (!problem.empty()) throw IoError(fmt::format("task {}: frame {}: {}", id, o.frame, problem));
    if (i + 1 < task.outputs.size() && task.outputs[i + 1].frame == o.frame) continue;
    std::error_code ec;
    const auto written = fs::last_write_time(o.path, ec);
    const double seconds =
        ec ? 0.0 : std::max(0.0, std::chrono::duration<double>(written - previous).count());
    if (!ec) previous = written;
    fmt::print("rivulet {}: frame {} ({}/{}) {:.2f} s {}\n", stage, o.frame,
               o.frame - m.first_frame + 1, m.frame_count(), seconds, task.outputs[i].path);
  }
  std::fflush(stdout);
}

}  // namespace rivulet::cli::farm
