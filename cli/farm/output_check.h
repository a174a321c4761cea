/// @file output_check.h
/// @brief What a farm task must have written, checked after it ran and again by `resume`:
/// checkpoints that read back with the shot's config hash and frame, AOV EXRs with every channel
/// (and the right rivulet/frame), VDBs with the `droplets` level set, images that decode in
/// full, a movie that is an MP4.
#pragma once

#include <string>

#include "cli/farm/manifest.h"

namespace rivulet::cli::farm {

/// Empty when `output` is there and valid; else what is wrong, naming the file.
std::string output_problem(const TaskOutput& output, const std::string& config_hash);

/// True when every output of `task` is valid.
bool task_outputs_valid(const Task& task, const std::string& config_hash);

}  // namespace rivulet::cli::farm
