// docs/cli.md is each command's `--help`: regenerating it from the binary under test must give
// the committed file, byte for byte (tests/cli/update_cli_docs.sh writes it).
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "shell_run.h"

namespace rivulet::test {
namespace {

namespace fs = std::filesystem;

TEST(CliDocs, ReferenceMatchesTheHelpOfEveryCommand) {
  TempDir dir("cli-docs");
  const fs::path fresh = dir.path() / "cli.md";
  const fs::path script = fs::path(RIVULET_SOURCE_DIR) / "tests/cli/update_cli_docs.sh";
  const ShellResult r = run_shell(
      "bash '" + script.string() + "' '" RIVULET_BINARY "' '" + fresh.string() + "'", dir.path());
  ASSERT_EQ(r.status, 0) << r.output;
  const std::string expected = read_text(fresh);
  const std::string committed = read_text(fs::path(RIVULET_SOURCE_DIR) / "docs/cli.md");
  ASSERT_NE(expected.find("## rivulet demo"), std::string::npos) << expected;
  if (committed != expected) {
    const ShellResult diff = run_shell(
        "diff -u '" RIVULET_SOURCE_DIR "/docs/cli.md' '" + fresh.string() + "' | head -60 || true",
        dir.path());
    FAIL() << "docs/cli.md differs from the binary's --help; run tests/cli/update_cli_docs.sh "
              "BUILD/bin/rivulet\n"
           << diff.output;
  }
}

TEST(CliDocs, EveryCommandHasASection) {
  const ShellResult help = run_shell("rivulet --help", fs::temp_directory_path());
  ASSERT_EQ(help.status, 0);
  const std::string committed = read_text(fs::path(RIVULET_SOURCE_DIR) / "docs/cli.md");
  const std::size_t at = help.output.find("Subcommands:");
  ASSERT_NE(at, std::string::npos) << help.output;
  std::size_t commands = 0;
  std::size_t pos = help.output.find("\n  ", at);
  while (pos != std::string::npos) {
    const std::size_t start = pos + 3;
    const std::size_t end = help.output.find(' ', start);
    const std::string name = help.output.substr(start, end - start);
    if (!name.empty() && std::islower(static_cast<unsigned char>(name[0]))) {
      ++commands;
      EXPECT_NE(committed.find("\n## rivulet " + name + "\n"), std::string::npos)
          << "docs/cli.md has no section for `rivulet " << name << "`";
    }
    pos = help.output.find("\n  ", start);
  }
  EXPECT_GE(commands, 1u);
}

}  // namespace
}  // namespace rivulet::test
