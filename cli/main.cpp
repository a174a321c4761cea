// The `rivulet` executable: common options, subcommand dispatch, error reporting
// ("rivulet ERROR: ..." on stderr, then the command line; exit 2 for usage errors, 1 for others,
// and the --json summary written on failure too: docs/cli.md), --version.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>

#include <fmt/format.h>
#include <oneapi/tbb/global_control.h>

#include "cli/child_process.h"
#include "cli/command.h"
#include "cli/library_versions.h"
#include "rivulet/core/atomic_file.h"
#include "rivulet/core/config.h"
#include "rivulet/core/error.h"
#include "rivulet/core/output_check.h"
#include "rivulet/core/version.h"

namespace rivulet::cli {

std::vector<std::pair<std::string, CommandSetup>>& registered_commands() {
  static std::vector<std::pair<std::string, CommandSetup>> commands;
  return commands;
}

int register_command(const std::string& name, CommandSetup setup) {
  registered_commands().emplace_back(name, std::move(setup));
  return static_cast<int>(registered_commands().size());
}

namespace {

// The command's summary with the keys every summary has: "status", "version", "arguments".
nlohmann::json with_run_fields(const CommonOptions& common, const nlohmann::json& summary,
                               const std::string& status) {
  nlohmann::json out = summary.is_object() ? summary : nlohmann::json::object();
  out["status"] = status;
  out["version"] = version();
  out["arguments"] = common.arguments;
  return out;
}

// A failed run writes its summary only where that cannot destroy a file that is not one: the
// path is free, or holds an earlier summary (a JSON object with a "status" or "command").
bool may_write_failure_summary(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status st = fs::symlink_status(path, ec);
  if (st.type() == fs::file_type::not_found) return true;
  if (ec || st.type() != fs::file_type::regular) return false;
  std::ifstream in(path);
  const nlohmann::json old = nlohmann::json::parse(in, nullptr, false);
  return old.is_object() && (old.contains("status") || old.contains("command"));
}

}  // namespace

namespace {
nlohmann::json last_summary;  // what this run wrote to --json (a command that fails after it)
}  // namespace

void write_json_summary(const CommonOptions& common, const nlohmann::json& summary) {
  if (common.json_path.empty()) return;
  last_summary = with_run_fields(common, summary, "ok");
  core::write_file_atomically(common.json_path, last_summary.dump(2) + "\n");
}

namespace {

// The --json summary of a failed run: status "error", the message and the exit status. Never
// throws (the run already failed; its own message is what counts).
void write_failure_summary(const CommonOptions& common, const std::string& command,
                           const std::string& message, int exit_status) {
  if (common.json_path.empty()) return;
  try {
    if (!may_write_failure_summary(common.json_path)) return;
    // A command that wrote its summary and then failed (`info` on unreadable files) keeps it.
    nlohmann::json summary = last_summary.is_object() ? last_summary : nlohmann::json::object();
    summary["error"] = message;
    summary["exit_status"] = exit_status;
    if (!command.empty() && !summary.contains("command")) summary["command"] = command;
    core::write_file_atomically(common.json_path,
                                with_run_fields(common, summary, "error").dump(2) + "\n");
  } catch (const std::exception&) {
  }
}

std::string version_text() {
  std::string text = fmt::format("rivulet {}\n", version());
  for (const auto& [name, ver] : library_versions()) {
    text += fmt::format("  {:<12} {}\n", name, ver);
  }
  return text;
}

// The first word of `words` that looks like an option ("--frmes"), or "".
std::string first_option_word(const std::vector<std::string>& words) {
  for (const std::string& w : words) {
    if (w.size() > 1 && w[0] == '-' && w != "--") return w;
  }
  return {};
}

// The name of the command given (its first subcommand), or "".
std::string command_name(const CLI::App& app) {
  const auto subcommands = app.get_subcommands();
  return subcommands.empty() ? std::string() : subcommands.front()->get_name();
}

// "unknown option '--frmes' for 'sim'; did you mean '--frames'?" (the command's options, then
// the common ones, are the candidates).
std::string unknown_option_text(const CLI::App& app, const std::string& word) {
  const auto subcommands = app.get_subcommands();
  std::vector<std::string> names;
  for (const CLI::App* scope : {subcommands.empty() ? &app : subcommands.front(), &app}) {
    for (const CLI::Option* option : scope->get_options()) {
      for (const std::string& name : option->get_lnames()) names.push_back("--" + name);
    }
  }
  std::string text = fmt::format("unknown option '{}'", word);
  if (!subcommands.empty()) text += " for '" + subcommands.front()->get_name() + "'";
  const std::string best = word.rfind("--", 0) == 0 ? core::nearest_name(word, names) : "";
  if (!best.empty()) text += fmt::format("; did you mean '{}'?", best);
  return text;
}

// CLI11's message, but "unknown option '--x'" for an unknown option (also where a typo left a
// required option missing: the typo is what to name) and, for a word that is no command,
// "unknown command 'X'; did you mean 'Y'? (commands: ...)".
std::string parse_error_text(const CLI::App& app, const CLI::ParseError& e) {
  std::vector<std::string> extras = app.remaining();
  if (dynamic_cast<const CLI::RequiredError*>(&e) != nullptr) {
    for (const CLI::App* sub : app.get_subcommands()) {
      const std::vector<std::string> more = sub->remaining();
      extras.insert(extras.end(), more.begin(), more.end());
    }
    const std::string typo = first_option_word(extras);
    return typo.empty() ? std::string(e.what()) : unknown_option_text(app, typo);
  }
  if (dynamic_cast<const CLI::ExtrasError*>(&e) == nullptr || extras.empty() ||
      extras.front().empty()) {
    return e.what();
  }
  const std::string& word = extras.front();
  if (word[0] == '-') return unknown_option_text(app, word);
  if (!app.get_subcommands().empty()) return e.what();
  std::string text = fmt::format("unknown command '{}'", word);
  std::vector<std::string> names;
  for (const auto& [name, setup] : registered_commands()) names.push_back(name);
  const std::string best = core::nearest_name(word, names);
  if (!best.empty()) text += fmt::format("; did you mean '{}'?", best);
  if (!names.empty()) text += fmt::format(" (commands: {})", fmt::join(names, ", "));
  return text;
}

// "rivulet ERROR: MESSAGE" and the command line on stderr, the failure summary; returns `status`.
int report_failure(const CLI::App& app, const CommonOptions& common, const std::string& message,
                   int status) {
  std::cerr << "rivulet ERROR: " << message << "\n  command: " << common.command_line << "\n";
  write_failure_summary(common, command_name(app), message, status);
  return status;
}

}  // namespace

int run(int argc, char** argv) {
  CLI::App app{"rivulet: water on glass for film pipelines (simulate, write AOVs/VDBs, composite)",
               "rivulet"};
  app.require_subcommand(0, 1);
  app.footer(
      "Exit status: 0 done, 1 runtime error, 2 usage error. --json FILE is written on failure "
      "too.\nLogs, exit status and --json: docs/index.md.");
  app.fallthrough();
  CommonOptions common;
  common.arguments.assign(argv, argv + argc);
  common.command_line = shell_quote(common.arguments);
  app.set_version_flag(
      "--version", [] { return version_text(); },
      "Print the version of rivulet "
      "and of the libraries it links");
  // trigger_on_parse: the common options take effect when they are read, so that they also hold
  // for the command's callback when given after the command's name (`rivulet sim ... -q`).
  app.add_flag("-v,--verbose", common.verbosity, "More messages (repeat for more)");
  app.add_flag("-q,--quiet", common.quiet, "No progress and no summary")->trigger_on_parse();
  app.add_option("--threads", common.threads, "Worker threads (0: all cores)")
      ->check(CLI::Range(0, 4096).description("0..4096"))
      ->trigger_on_parse();
  app.add_option("--json", common.json_path, "Write a machine-readable summary to FILE")
      ->trigger_on_parse();

  auto& commands = registered_commands();
  std::sort(commands.begin(), commands.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });
  for (auto& entry : commands) entry.second(app, common);

  std::unique_ptr<tbb::global_control> threads;
  app.parse_complete_callback([&] {
    // --json is checked before any work, as the command's other outputs are (a folder or a FIFO
    // in its place used to fail only after the whole run).
    core::RunFiles().output("--json", common.json_path).check();
    if (common.threads > 0) {
      threads = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism,
                                                      static_cast<std::size_t>(common.threads));
    }
  });

  try {
    app.parse(argc, argv);
    if (app.get_subcommands().empty()) {
      std::cout << app.help();
    }
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    const std::string message = parse_error_text(app, e);
    std::cerr << "rivulet ERROR: " << message << "\n";
    std::cerr << "usage: rivulet [OPTIONS] COMMAND [ARGS]  (rivulet --help lists the commands)\n";
    write_failure_summary(common, command_name(app), message, kExitUsage);
    return kExitUsage;
  } catch (const UsageError& e) {
    return report_failure(app, common, e.what(), kExitUsage);
  } catch (const std::bad_alloc&) {
    return report_failure(app, common, "out of memory", kExitFailure);
  } catch (const std::exception& e) {
    return report_failure(app, common, e.what(), kExitFailure);
  }
  return 0;
}

}  // namespace rivulet::cli

int main(int argc, char** argv) {
  rivulet::core::install_signal_cleanup();
  return rivulet::cli::run(argc, argv);
}
