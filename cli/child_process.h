/// @file child_process.h
/// @brief Running a program as a child process without a shell (posix_spawn), so that the
/// command a user is shown is exactly the command that ran, and quoting a command for display
/// so that pasting it into a POSIX shell runs the same argv.
#pragma once

#include <string>
#include <vector>

namespace rivulet::cli {

/// Runs `program` with `argv` (argv[0] included), stdin/stdout/stderr inherited, and waits for
/// it. Returns the exit status; a child killed by a signal returns 128 + the signal number.
/// Throws rivulet::Error naming the program when it cannot be started.
int run_child(const std::string& program, const std::vector<std::string>& argv);

/// The path of the running executable (/proc/self/exe resolved).
std::string self_executable();

/// Searches $PATH for an executable named `name`; empty when there is none.
std::string find_in_path(const std::string& name);

/// `argv` as one line for a POSIX shell: words with no special characters as they are, others
/// in double quotes when that is safe (no $ ` \ " !), else in single quotes.
std::string shell_quote(const std::vector<std::string>& argv);

}  // namespace rivulet::cli
