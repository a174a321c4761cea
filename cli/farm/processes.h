/// @file processes.h
/// @brief The child processes of `rivulet farm`, started without a shell (posix_spawnp): a
/// scheduler client whose output is read (sbatch, squeue, scancel), and a task script whose
/// output is appended to its log (the local scheduler).
#pragma once

#include <sys/types.h>

#include <string>
#include <utility>
#include <vector>

namespace rivulet::cli::farm {

struct Captured {
  int status = 0;   ///< exit status; 128 + signal when killed; 127 when it could not start
  std::string out;  ///< stdout and stderr together
};

/// Runs argv (argv[0] looked up on PATH) with stdin from /dev/null and waits for it.
Captured capture(const std::vector<std::string>& argv);

/// Starts argv with stdout and stderr appended to `log` and `env` added to the environment.
/// Throws rivulet::Error naming the program or the log when it cannot.
pid_t spawn_logged(const std::vector<std::string>& argv, const std::string& log,
                   const std::vector<std::pair<std::string, std::string>>& env);

/// Waits for any child: its pid and exit status (128 + signal when killed).
std::pair<pid_t, int> wait_any_child();

}  // namespace rivulet::cli::farm
