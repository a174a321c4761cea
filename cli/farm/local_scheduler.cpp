// The local scheduler: stages in graph order, each stage's tasks on up to N worker processes
// (see local_scheduler.h).
#include "cli/farm/local_scheduler.h"

#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <deque>
#include <filesystem>
#include <fstream>

#include <fmt/format.h>

#include "cli/farm/processes.h"
#include "rivulet/core/atomic_file.h"
#include "rivulet/core/error.h"

namespace rivulet::cli::farm {
namespace {

namespace fs = std::filesystem;

std::string pid_file(const std::string& job_dir) {
  return job_dir + "/local.pid";
}

// JOBDIR/local.pid while this process runs the job folder.
class PidFile {
 public:
  explicit PidFile(std::string job_dir) : path_(pid_file(job_dir)) {
    if (const int other = running_local_submitter(job_dir); other != 0) {
      throw UsageError(fmt::format("{}: rivulet farm (pid {}) is already running this job folder",
                                   job_dir, other));
    }
    core::write_file_atomically(path_, std::to_string(::getpid()) + "\n");
  }
  ~PidFile() {
    std::error_code ec;
    fs::remove(path_, ec);
  }
  PidFile(const PidFile&) = delete;
  PidFile& operator=(const PidFile&) = delete;

 private:
  std::string path_;
};

struct Running {
  std::string id;
  std::chrono::steady_clock::time_point start;
};

// Runs one stage's `indices`; returns the ids of the failed tasks.
std::vector<std::string> run_stage(const Stage& stage, const std::vector<int>& indices, int workers,
                                   bool quiet) {
  std::deque<int> waiting(indices.begin(), indices.end());
  std::map<pid_t, Running> running;
  std::vector<std::string> failed;
  while (!waiting.empty() || !running.empty()) {
    while (!waiting.empty() && static_cast<int>(running.size()) < workers) {
      const Task& task = stage.tasks.at(static_cast<std::size_t>(waiting.front()));
      waiting.pop_front();
      const pid_t pid = spawn_logged({"bash", stage.script}, task.log,
                                     {{"RIVULET_FARM_TASK_INDEX", std::to_string(task.index)}});
      running[pid] = {task.id, std::chrono::steady_clock::now()};
    }
    const auto [pid, status] = wait_any_child();
    const auto it = running.find(pid);
    if (it == running.end()) continue;
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - it->second.start).count();
    if (status != 0) failed.push_back(it->second.id);
    if (!quiet) {
      fmt::print(stderr, "rivulet farm: {} {} in {:.1f} s\n", it->second.id,
                 status == 0 ? "done" : fmt::format("failed (status {})", status), seconds);
    }
    running.erase(it);
  }
  return failed;
}

}  // namespace

int running_local_submitter(const std::string& job_dir) {
  std::ifstream in(pid_file(job_dir));
  int pid = 0;
  if (!(in >> pid) || pid <= 0) return 0;
  if (pid == ::getpid()) return 0;
  return ::kill(pid, 0) == 0 ? pid : 0;
}

std::vector<std::string> run_local(const Manifest& m,
                                   const std::map<std::string, std::vector<int>>& selection,
                                   int workers, bool quiet) {
  if (workers < 1) throw UsageError(fmt::format("--workers {} must be at least 1", workers));
  const PidFile pid_file(m.job_dir);
  std::vector<std::string> failed;
  for (const Stage& stage : m.stages) {
    const auto it = selection.find(stage.name);
    if (it == selection.end() || it->second.empty()) continue;
    if (!failed.empty()) {
      for (const int i : it->second) failed.push_back(stage.tasks.at(i).id);
      continue;
    }
    const std::vector<std::string> stage_failed = run_stage(stage, it->second, workers, quiet);
    failed.insert(failed.end(), stage_failed.begin(), stage_failed.end());
  }
  return failed;
}

}  // namespace rivulet::cli::farm
