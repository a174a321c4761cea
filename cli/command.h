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
  std::string command_line;  ///< the whole command line, for output metadata
};

/// Adds a subcommand to `app`. The subcommand's callback does the work and throws
/// rivulet::Error on failure.
using CommandSetup = std::function<void(CLI::App& app, CommonOptions& common)>;

/// Registers a command (called from static initialisers in the command files).
int register_command(const std::string& name, CommandSetup setup);
/// All registered commands, sorted by name.
std::vector<std::pair<std::string, CommandSetup>>& registered_commands();

/// Writes `summary` to common.json_path if one was given (atomically).
void write_json_summary(const CommonOptions& common, const nlohmann::json& summary);

}  // namespace rivulet::cli

#define RIVULET_COMMAND(name, setup)                    \
  static const int rivulet_command_registered_##setup = \
      ::rivulet::cli::register_command(name, setup)
