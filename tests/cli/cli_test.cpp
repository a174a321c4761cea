// Whole-binary tests of `rivulet`: --version names the five libraries with the versions their
// own tools and headers report, --help lists the common options, and an unknown option or
// subcommand fails by name with the usage line.
#include <filesystem>
#include <regex>
#include <string>

#include <embree3/rtcore_config.h>
#include <gtest/gtest.h>

#include "shell_run.h"

namespace {

using rivulet::test::run_shell;
using rivulet::test::ShellResult;

// Runs a command line (`rivulet` is the binary under test) and returns its status and output.
ShellResult run(const std::string& command) {
  return run_shell(command, std::filesystem::temp_directory_path());
}

std::string rivulet(const std::string& args) {
  return "rivulet " + args;
}

std::string trimmed(std::string s) {
  while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
  return s;
}

// The version --version prints on the line of `name`.
std::string reported_version(const std::string& version_text, const std::string& name) {
  std::smatch m;
  if (!std::regex_search(version_text, m, std::regex(name + R"(\s+([0-9][0-9.]*))"))) return "";
  return m[1];
}

// `tool` reports `reported` or a longer form of it (2.4.7 for 2.4.7.1, 10.0.1 for 10.0.1abi10).
void expect_same_version(const std::string& reported, const std::string& tool) {
  ASSERT_FALSE(reported.empty());
  EXPECT_EQ(tool.compare(0, reported.size(), reported), 0) << reported << " vs " << tool;
  if (tool.size() > reported.size()) {
    EXPECT_FALSE(std::isdigit(static_cast<unsigned char>(tool[reported.size()])))
        << reported << " vs " << tool;
  }
}

TEST(Cli, VersionNamesTheFiveLibraries) {
  const ShellResult r = run(rivulet("--version"));
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(r.output.rfind("rivulet ", 0), 0u) << r.output;
  const std::pair<const char*, const char*> wanted[] = {{"OpenVDB", "10.0."},
                                                        {"OpenEXR", "3.1."},
                                                        {"OpenColorIO", "2.1."},
                                                        {"OpenImageIO", "2.4."},
                                                        {"Embree", "3.13."}};
  for (const auto& [name, prefix] : wanted) {
    const std::string v = reported_version(r.output, name);
    EXPECT_EQ(v.rfind(prefix, 0), 0u) << name << " " << v << "\n" << r.output;
  }
}

TEST(Cli, VersionsMatchWhatTheLibrariesReport) {
  const std::string text = run(rivulet("--version")).output;
  for (const char* package : {"OpenColorIO", "OpenImageIO", "OpenEXR"}) {
    const ShellResult tool = run(std::string("pkg-config --modversion ") + package);
    if (tool.status != 0) GTEST_SKIP() << "pkg-config does not know " << package;
    expect_same_version(reported_version(text, package), trimmed(tool.output));
  }
  const ShellResult vdb = run("vdb_print --version");
  std::smatch m;
  if (vdb.status == 0 &&
      std::regex_search(vdb.output, m, std::regex(R"(library version: (\S+))"))) {
    expect_same_version(reported_version(text, "OpenVDB"), m[1]);
  } else {
    ADD_FAILURE() << "vdb_print --version: " << vdb.output;
  }
  expect_same_version(reported_version(text, "Embree"), RTC_VERSION_STRING);
}

TEST(Cli, HelpListsCommonOptions) {
  const ShellResult r = run(rivulet("--help"));
  ASSERT_EQ(r.status, 0) << r.output;
  for (const char* option : {"--version", "--verbose", "--quiet", "--threads", "--json"}) {
    EXPECT_NE(r.output.find(option), std::string::npos) << option << "\n" << r.output;
  }
}

TEST(Cli, UnknownOptionFailsByName) {
  const ShellResult r = run(rivulet("--no-such-option"));
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.output.find("rivulet ERROR: unknown option '--no-such-option'"), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("usage: rivulet"), std::string::npos) << r.output;
}

TEST(Cli, UnknownSubcommandFailsByName) {
  const ShellResult r = run(rivulet("bogus-command"));
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.output.find("rivulet ERROR: unknown command 'bogus-command'"), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("usage: rivulet"), std::string::npos) << r.output;
}

TEST(Cli, MisspeltCommandIsSuggested) {
  const std::string help = run(rivulet("--help")).output;
  std::smatch m;
  if (!std::regex_search(help, m, std::regex(R"(Subcommands:\n  ([a-z]{3,}) )"))) {
    GTEST_SKIP() << "no commands in this build yet";
  }
  const std::string command = m[1];
  const std::string misspelt = command.substr(0, command.size() - 1) + "q";
  const ShellResult r = run(rivulet(misspelt));
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.output.find("unknown command '" + misspelt + "'; did you mean '" + command + "'?"),
            std::string::npos)
      << r.output;
}

TEST(Cli, CommonOptionsWorkAfterTheCommandName) {
  if (run(rivulet("--help")).output.find("\n  sim ") == std::string::npos) {
    GTEST_SKIP() << "no sim command in this build yet";
  }
  rivulet::test::TempDir dir("cli-common");
  const std::string sim = "cd '" + dir.path().string() +
                          "' && : > c.yaml && rivulet sim --config c.yaml --frames 1 --aov "
                          "o.####.exr";
  const ShellResult loud = run(sim);
  ASSERT_EQ(loud.status, 0) << loud.output;
  EXPECT_NE(loud.output.find("rivulet sim: frame 1 (1/1) "), std::string::npos) << loud.output;
  const ShellResult quiet = run(sim + " -q --json s.json");
  ASSERT_EQ(quiet.status, 0) << quiet.output;
  EXPECT_EQ(quiet.output, "");
  EXPECT_TRUE(std::filesystem::exists(dir.path() / "s.json"));
}

TEST(Cli, BadThreadsValueFails) {
  const ShellResult r = run(rivulet("--threads -3"));
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.output.find("--threads: Value -3 not in range 0 to 4096"), std::string::npos)
      << r.output;
}

}  // namespace
