// The `rivulet` executable: common options, subcommand dispatch, error reporting
// ("rivulet ERROR: ..." on stderr, then the command line, exit 1), --version.
#include <cstdio>
#include <iostream>
#include <memory>

#include <fmt/format.h>
#include <oneapi/tbb/global_control.h>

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

void write_json_summary(const CommonOptions& common, const nlohmann::json& summary) {
  if (common.json_path.empty()) return;
  core::write_file_atomically(common.json_path, summary.dump(2) + "\n");
}

namespace {

std::string version_text() {
  std::string text = fmt::format("rivulet {}\n", version());
  for (const auto& [name, ver] : library_versions()) {
    text += fmt::format("  {:<12} {}\n", name, ver);
  }
  return text;
}

std::string join_args(int argc, char** argv) {
  std::string s;
  for (int i = 0; i < argc; ++i) {
    if (i) s += ' ';
    s += argv[i];
  }
  return s;
}

// CLI11's message, but "unknown option '--x'" for an unknown option and, for a word that is no
// command, "unknown command 'X'; did you mean 'Y'? (commands: ...)".
std::string parse_error_text(const CLI::App& app, const CLI::ParseError& e) {
  const std::vector<std::string> extras = app.remaining();
  if (dynamic_cast<const CLI::ExtrasError*>(&e) == nullptr || extras.empty() ||
      extras.front().empty()) {
    return e.what();
  }
  const std::string& word = extras.front();
  if (word[0] == '-') {
    return fmt::format("unknown option '{}'{}", word,
                       app.get_subcommands().empty()
                           ? ""
                           : " for '" + app.get_subcommands().front()->get_name() + "'");
  }
  if (!app.get_subcommands().empty()) return e.what();
  std::string text = fmt::format("unknown command '{}'", word);
  std::vector<std::string> names;
  for (const auto& [name, setup] : registered_commands()) names.push_back(name);
  const std::string best = core::nearest_name(word, names);
  if (!best.empty()) text += fmt::format("; did you mean '{}'?", best);
  if (!names.empty()) text += fmt::format(" (commands: {})", fmt::join(names, ", "));
  return text;
}

}  // namespace

int run(int argc, char** argv) {
  CLI::App app{"rivulet: water on glass for film pipelines (simulate, write AOVs/VDBs, composite)",
               "rivulet"};
  app.require_subcommand(0, 1);
  app.fallthrough();
  CommonOptions common;
  common.command_line = join_args(argc, argv);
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
    std::cerr << "rivulet ERROR: " << parse_error_text(app, e) << "\n";
    std::cerr << "usage: rivulet [OPTIONS] COMMAND [ARGS]  (rivulet --help lists the commands)\n";
    return e.get_exit_code() == 0 ? 2 : e.get_exit_code();
  } catch (const Error& e) {
    std::cerr << "rivulet ERROR: " << e.what() << "\n  command: " << common.command_line << "\n";
    return 1;
  } catch (const std::bad_alloc&) {
    std::cerr << "rivulet ERROR: out of memory\n  command: " << common.command_line << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "rivulet ERROR: " << e.what() << "\n  command: " << common.command_line << "\n";
    return 1;
  }
  return 0;
}

}  // namespace rivulet::cli

int main(int argc, char** argv) {
  rivulet::core::install_signal_cleanup();
  return rivulet::cli::run(argc, argv);
}
