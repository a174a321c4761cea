/// @file command.h
/// @brief Subcommand plumbing of the `rivulet` executable. Each command lives in its own file and
/// registers itself with RIVULET_COMMAND; main.cpp parses, sets up threads, and turns errors into
/// a one-line message and a non-zero exit.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

namespace rivulet::cli {

/// Options every command has.
struct CommonOptions {
  int verbosity = 0;         ///< -v (repeatable)
  bool quiet = false;        ///< -q: no progress, no summary
  int threads = 0;           ///< --threads N (0: all cores)
  std::string json_path;     ///< --json FILE: machine-readable summary
  std::string command_line;  ///< the whole command line, shell-quoted (rerunnable), for metadata
  std::vector<std::string> arguments;  ///< argv as given, for the --json summary
};

/// Adds a subcommand to `app`. The subcommand's callback does the work and throws
/// rivulet::Error on failure.
using CommandSetup = std::function<void(CLI::App& app, CommonOptions& common)>;

/// Registers a command (called from static initialisers in the command files).
int register_command(const std::string& name, CommandSetup setup);
/// All registered commands, sorted by name.
std::vector<std::pair<std::string, CommandSetup>>& registered_commands();

/// Writes `summary` to common.json_path if one was given (atomically), with "status": "ok",
/// "version" and "arguments" added (docs/cli.md "Machine-readable summary").
void write_json_summary(const CommonOptions& common, const nlohmann::json& summary);

/// Exit status of a command that failed (docs/cli.md "Exit status"): 2 for a usage error (the
/// command line is wrong), 1 for any other error.
inline constexpr int kExitUsage = 2;
inline constexpr int kExitFailure = 1;

}  // namespace rivulet::cli

#define RIVULET_COMMAND(name, setup)                    \
  static const int rivulet_command_registered_##setup = \
      ::rivulet::cli::register_command(name, setup)
