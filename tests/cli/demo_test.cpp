// `rivulet demo`: its refusals (fast), and a small end-to-end run (label `long`) that checks
// every output is on disk and that the commands it printed, run again by hand, rewrite the same
// outputs byte for byte (so they are the commands it ran).
#include <filesystem>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "shell_run.h"

namespace rivulet::test {
namespace {

namespace fs = std::filesystem;

std::size_t count_files(const fs::path& dir, const std::string& ext) {
  std::size_t n = 0;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) n += e.path().extension() == ext;
  return n;
}

bool binary_has_command(const std::string& name) {
  const ShellResult r = run_shell("rivulet --help", fs::temp_directory_path());
  return r.output.find("\n  " + name + " ") != std::string::npos;
}

TEST(Demo, RefusesAMalformedResolution) {
  TempDir dir("demo");
  const ShellResult r = run_shell("rivulet demo --out out --resolution 1280by720", dir.path());
  EXPECT_EQ(r.status, 2);  // a usage error
  EXPECT_NE(r.output.find("rivulet ERROR: --resolution '1280by720' is not WIDTHxHEIGHT"),
            std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(dir.path() / "out")) << "nothing is written before the options check";
}

TEST(Demo, RefusesZeroFramesAndNegativeRain) {
  TempDir dir("demo");
  ShellResult r = run_shell("rivulet demo --out out --frames 0", dir.path());
  EXPECT_EQ(r.status, 2);  // usage errors
  EXPECT_NE(r.output.find("--frames 0 is outside 1 to 10000"), std::string::npos) << r.output;
  r = run_shell("rivulet demo --out out --rain-mm-h -3", dir.path());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("--rain-mm-h -3 is outside 0 to 500"), std::string::npos) << r.output;
  r = run_shell("rivulet demo --out out --seed 9007199254740993", dir.path());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("--seed 9007199254740993 is outside 0 to 2^53-1 (9007199254740991)"),
            std::string::npos)
      << r.output;
}

TEST(Demo, AnOutputFolderThatCannotBeMadeIsAnErrorNamingIt) {
  TempDir dir("demo");
  run_shell("touch blocker", dir.path());
  const ShellResult r = run_shell("rivulet demo --out blocker/out --frames 2", dir.path());
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("cannot create folder blocker/out/"), std::string::npos) << r.output;
}

TEST(Demo, WritesThePlateFramesAndAConfigExtendingAgedWindow) {
  TempDir dir("demo");
  // Plate and config come first; the later stages run too where this build has them (quick at
  // 160x90 and 3 frames). Whatever they do, the first two stages' files must be there.
  const ShellResult r = run_shell(
      "rivulet demo --out out --frames 3 --resolution 160x90 --no-movie "
      "|| echo demo-exit=$?",
      dir.path());
  const fs::path out = dir.path() / "out";
  EXPECT_EQ(count_files(out / "plate", ".exr"), 3u) << r.output;
  EXPECT_TRUE(fs::exists(out / "plate" / "street.0001.exr"));
  EXPECT_TRUE(fs::exists(out / "plate" / "street.0003.exr"));
  const std::string yaml = read_text(out / "demo.yaml");
  EXPECT_NE(yaml.find("extends: aged-window\n"), std::string::npos) << yaml;
  EXPECT_NE(yaml.find("rain: { rate_mm_h: 40 }"), std::string::npos) << yaml;
  // A 160x90 pane keeps the plate's 16:9 shape: 0.32 m x 0.18 m.
  EXPECT_NE(yaml.find("pane: { width_m: 0.3200, height_m: 0.1800 }"), std::string::npos) << yaml;
  EXPECT_NE(r.output.find("plate "), std::string::npos) << r.output;
}

// The lines the demo printed under "To redo each step by hand:".
std::vector<std::string> printed_commands(const std::string& output) {
  std::vector<std::string> commands;
  const std::size_t at = output.find("To redo each step by hand:\n");
  if (at == std::string::npos) return commands;
  std::istringstream in(output.substr(at));
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line) && line.rfind("  rivulet ", 0) == 0) {
    commands.push_back(line.substr(2));
  }
  return commands;
}

TEST(LongDemo, SmallRunWritesEveryOutputAndPrintsTheCommandsItRan) {
  for (const char* cmd : {"sim", "comp", "review"}) {
    if (!binary_has_command(cmd)) GTEST_SKIP() << "this build has no `rivulet " << cmd << "` yet";
  }
  TempDir dir("demo-e2e");
  const ShellResult r =
      run_shell("rivulet demo --out out --frames 4 --resolution 320x180", dir.path());
  ASSERT_EQ(r.status, 0) << r.output;
  const fs::path out = dir.path() / "out";
  EXPECT_EQ(count_files(out / "plate", ".exr"), 4u);
  EXPECT_EQ(count_files(out / "aov", ".exr"), 4u);
  const bool sim_writes_vdb =
      run_shell("rivulet sim --help", dir.path()).output.find("--vdb") != std::string::npos;
  if (sim_writes_vdb) {
    EXPECT_EQ(count_files(out / "vdb", ".vdb"), 4u);
  }
  EXPECT_EQ(count_files(out / "comp", ".exr"), 4u);
  EXPECT_EQ(count_files(out / "review", ".jpg"), 4u);
  EXPECT_TRUE(fs::exists(out / "review" / "contact-sheet.png"));
  for (const char* stage : {"plate", "sim", "comp", "review"}) {
    EXPECT_TRUE(std::regex_search(r.output,
                                  std::regex(std::string("\n  ") + stage + " +[0-9]+\\.[0-9] s ")))
        << "no time printed for " << stage << "\n"
        << r.output;
  }

  const std::vector<std::string> commands = printed_commands(r.output);
  ASSERT_EQ(commands.size(), 3u) << r.output;
  EXPECT_EQ(commands[0].rfind("rivulet sim --config out/demo.yaml --frames 1-4 --aov ", 0), 0u);
  EXPECT_NE(commands[1].find("--plate-colorspace ACEScg"), std::string::npos) << commands[1];
  EXPECT_NE(commands[1].find("--mode refract --frames"), std::string::npos) << commands[1];
  EXPECT_NE(commands[2].find("--display \"sRGB - Display\" --view \"ACES 1.0 - SDR Video\""),
            std::string::npos)
      << commands[2];

  // Run the printed sim and comp commands again: they must write the same bytes.
  const std::string aov_before = read_text(out / "aov" / "drops.0003.exr");
  const std::string comp_before = read_text(out / "comp" / "wet.0003.exr");
  fs::remove(out / "aov" / "drops.0003.exr");
  fs::remove(out / "comp" / "wet.0003.exr");
  const ShellResult again = run_shell(commands[0] + "\n" + commands[1], dir.path());
  ASSERT_EQ(again.status, 0) << again.output;
  EXPECT_EQ(read_text(out / "aov" / "drops.0003.exr"), aov_before);
  EXPECT_EQ(read_text(out / "comp" / "wet.0003.exr"), comp_before);
}

}  // namespace
}  // namespace rivulet::test
