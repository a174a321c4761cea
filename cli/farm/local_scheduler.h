/// @file local_scheduler.h
/// @brief `--scheduler local`: the job graph on this machine, with N worker processes. Each task
/// runs its stage's batch script (the one Slurm would run, so retries and logs are the same),
/// with RIVULET_FARM_TASK_INDEX for the array index and its output appended to its log. A stage
/// starts when every task of the stages it follows succeeded.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "cli/farm/manifest.h"

namespace rivulet::cli::farm {

/// Runs the tasks of `selection` (stage name -> task indices; stages not named are skipped),
/// `workers` at once. Returns the ids of the tasks that failed or never ran because a stage
/// before them failed (empty when every task succeeded). `quiet`: no line per task on stderr.
std::vector<std::string> run_local(const Manifest& manifest,
                                   const std::map<std::string, std::vector<int>>& selection,
                                   int workers, bool quiet);

/// JOBDIR/local.pid: the pid of a `rivulet farm` running the job folder here; 0 when none runs.
int running_local_submitter(const std::string& job_dir);

}  // namespace rivulet::cli::farm
