/// @file manifest.h
/// @brief The job folder's manifest (docs/farm.md "The manifest"): the job graph of a shot as
/// stages of tasks, each task with its frames, the `rivulet` command it runs, its log and the
/// outputs it must leave. It is the contract with schedulers: `rivulet farm submit` writes it,
/// the task scripts and `status`/`resume` read it, and another scheduler's submitter can be
/// written from it alone.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli/farm/shot.h"

namespace rivulet::cli::farm {

/// One file a task must leave, and what it must hold (output_check.h).
struct TaskOutput {
  std::string path;
  std::string kind;  ///< checkpoint | aov | vdb | image | movie
  int frame = 0;
};

struct Task {
  std::string id;  ///< "<stage>.<index>"
  int index = 0;   ///< the array index
  int first_frame = 0, last_frame = 0;
  std::vector<std::string> command;  ///< argv; argv[0] is the rivulet executable
  std::string log;                   ///< absolute path
  std::vector<TaskOutput> outputs;   ///< in frame order
};

struct Stage {
  std::string name;                ///< sim | outputs | comp | review
  std::vector<std::string> after;  ///< stages whose every task must succeed first
  std::string script;              ///< absolute path of its batch script
  std::vector<Task> tasks;
};

struct Manifest {
  static constexpr int kVersion = 1;
  std::string job_dir;  ///< absolute
  std::string rivulet;  ///< the executable the tasks run
  std::string shot_name, shot_file, config_hash;
  int first_frame = 0, last_frame = 0, chunk = 8;
  SchedulerOptions scheduler;
  std::vector<Stage> stages;

  const Stage& stage(const std::string& name) const;
  /// The task "<stage>.<index>"; throws UsageError naming the id when there is none.
  const Task& task(const std::string& id) const;
  int frame_count() const { return last_frame - first_frame + 1; }
};

nlohmann::json to_json(const Manifest& manifest);
/// Throws IoError naming `where` for a manifest of another version or with missing fields.
Manifest manifest_from_json(const nlohmann::json& j, const std::string& where);

/// JOBDIR/manifest.json
std::string manifest_path(const std::string& job_dir);
/// Reads JOBDIR/manifest.json. Throws IoError naming the file.
Manifest read_manifest(const std::string& job_dir);

}  // namespace rivulet::cli::farm
