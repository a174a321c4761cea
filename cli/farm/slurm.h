/// @file slurm.h
/// @brief Slurm through its own clients: a reachability check (`scontrol ping`), array
/// submission with `afterok` dependencies, throttling and --kill-on-invalid-dep=yes (`sbatch`),
/// the queue (`squeue`, no accounting: a small farm runs no slurmdbd) and cancelling (`scancel`).
/// Every client reads SLURM_CONF (or /etc/slurm/slurm.conf); each call has a time limit, since a
/// client talking to a busy port hangs.
#pragma once

#include <string>
#include <vector>

#include "cli/farm/manifest.h"

namespace rivulet::cli::farm {

/// Throws UsageError naming sbatch when it is not on PATH, and naming SLURM_CONF and what
/// `scontrol ping` said when no controller answers.
void check_slurm_reachable();

/// True when sbatch is on PATH.
bool slurm_installed();

/// Submits the tasks `indices` of `stage` as one array job after every job of `after` succeeded
/// (afterok); returns the job id. Throws Error with sbatch's message.
std::string submit_stage(const Manifest& manifest, const Stage& stage,
                         const std::vector<int>& indices, const std::vector<std::string>& after);

/// One array task in the queue.
struct QueuedTask {
  std::string job_id;
  int index = -1;
  std::string state;   ///< PENDING, RUNNING, COMPLETING, ...
  std::string reason;  ///< why it is pending (Dependency, DependencyNeverSatisfied, ...)
};

/// The queued (pending or running) array tasks of the jobs `job_ids`.
std::vector<QueuedTask> queued_tasks(const std::vector<std::string>& job_ids);

/// Cancels the jobs `job_ids` (scancel). Throws Error with scancel's message.
void cancel_jobs(const std::vector<std::string>& job_ids);

/// "0-5", "1,3,7-9": array indices for sbatch --array.
std::string array_list(const std::vector<int>& indices);

}  // namespace rivulet::cli::farm
