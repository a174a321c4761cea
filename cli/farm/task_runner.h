/// @file task_runner.h
/// @brief One farm task as its batch script runs it (`rivulet farm task JOBDIR ID`): the task's
/// `rivulet` command, then a check of every output it must leave, with one parseable line per
/// frame in the log, the same shape as every command's progress off a terminal:
///
///   rivulet comp: frame 1012 (12/48) 2.31 s /shots/rain/render/comp/rain.1012.exr
///
/// (frame, its place in the shot, the seconds since the previous frame's output was written).
#pragma once

#include <string>

#include "cli/farm/manifest.h"

namespace rivulet::cli::farm {

/// Runs task `id` of `manifest`. Throws rivulet::Error naming the task and the command when the
/// command fails, or the frame and the file when an output is missing or invalid.
void run_task(const Manifest& manifest, const std::string& id);

}  // namespace rivulet::cli::farm
