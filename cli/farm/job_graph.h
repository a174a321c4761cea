/// @file job_graph.h
/// @brief A shot as a job graph (docs/farm.md "The job graph"): the simulation in one task that
/// writes a checkpoint before each chunk; the AOVs and VDBs in one array task per chunk, each
/// resumed from its checkpoint; the comp in one array task per chunk (each frame of a comp
/// equals the sequence's); the review after every comp chunk. Writing the job folder: the
/// manifest, one batch script per stage (bounded retries inside), the logs folder.
#pragma once

#include <string>

#include "cli/farm/manifest.h"
#include "cli/farm/shot.h"

namespace rivulet::cli::farm {

/// The job graph of `shot` in chunks of shot.chunk frames, with its job folder `job_dir` and the
/// executable `rivulet` the tasks run.
Manifest make_job_graph(const Shot& shot, const std::string& job_dir, const std::string& rivulet);

/// What `rivulet farm plan` prints: stages, their dependencies, tasks, frames and commands.
std::string describe_job_graph(const Manifest& manifest);

/// The batch script of a stage: #SBATCH lines with the scheduler options, the task index from
/// SLURM_ARRAY_TASK_ID (or RIVULET_FARM_TASK_INDEX, for other schedulers), and a bounded retry
/// loop around `rivulet farm task JOBDIR ID`.
std::string stage_script(const Manifest& manifest, const Stage& stage);

/// Writes JOBDIR (manifest.json, scripts/, logs/, checkpoints/) and the shot's output folders.
/// Throws IoError when JOBDIR holds another shot's manifest or cannot be written.
void write_job_folder(const Manifest& manifest);

}  // namespace rivulet::cli::farm
