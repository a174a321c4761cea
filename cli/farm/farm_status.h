/// @file farm_status.h
/// @brief `rivulet farm status`: per stage, frames done, failed, running and pending, from the
/// manifest, the task logs (the retry loop's "attempt", "done" and "failed" lines, the per-frame
/// lines, Slurm's "CANCELLED" line) and the queue (squeue; no accounting database needed).
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli/farm/manifest.h"
#include "cli/farm/slurm.h"
#include "cli/farm/submissions.h"

namespace rivulet::cli::farm {

struct TaskStatus {
  std::string id;
  /// done | running | pending | failed | cancelled | killed | not run
  std::string state;
  int frames = 0;
  int frames_done = 0;  ///< frames the task reported as written and checked
  std::string detail;   ///< the job id, the pending reason, the log's last error line
};

struct StageStatus {
  std::string name;
  int frames = 0, done = 0, failed = 0, running = 0, pending = 0;
  std::vector<TaskStatus> tasks;
};

/// What a task's log says about its last attempt (exposed for tests).
struct LogSummary {
  bool started = false;    ///< an "attempt" line
  std::string end;         ///< "", "done", "failed" or "cancelled"
  int frames_done = 0;     ///< frame lines after the last attempt line
  std::string last_error;  ///< the last "rivulet ERROR" line after the last attempt line
};
LogSummary summarize_log(const std::string& text, const std::string& stage);

/// The status of every stage. `queue` is the scheduler's view of the submitted jobs (empty for
/// the local scheduler); `local_running` whether a local `rivulet farm` runs the folder now.
std::vector<StageStatus> farm_status(const Manifest& manifest,
                                     const std::vector<Submission>& submissions,
                                     const std::vector<QueuedTask>& queue, bool local_running);

/// The table `farm status` prints.
std::string format_status(const Manifest& manifest, const std::vector<StageStatus>& stages);
/// The same as JSON (for --json).
nlohmann::json status_json(const std::vector<StageStatus>& stages);

}  // namespace rivulet::cli::farm
