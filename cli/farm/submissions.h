/// @file submissions.h
/// @brief What was handed to a scheduler, kept in JOBDIR/submissions.json so that `status`
/// and `resume` find the jobs again: per submission the scheduler, the stage, the job id and
/// the task indices.
#pragma once

#include <string>
#include <vector>

namespace rivulet::cli::farm {

struct Submission {
  std::string scheduler;  ///< slurm | local
  std::string stage;
  std::string job_id;        ///< Slurm's job id; the submitting pid for local
  std::vector<int> indices;  ///< the tasks (array indices) submitted
};

/// The submissions of a job folder, oldest first (none when the file is absent).
std::vector<Submission> read_submissions(const std::string& job_dir);
/// Adds `added` to JOBDIR/submissions.json (rewritten atomically).
void append_submissions(const std::string& job_dir, const std::vector<Submission>& added);

/// The latest submission of task `index` of `stage`, or nullptr.
const Submission* latest_submission(const std::vector<Submission>& all, const std::string& stage,
                                    int index);

}  // namespace rivulet::cli::farm
