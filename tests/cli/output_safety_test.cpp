// Whole-command tests of the one output rule as users meet it: --json through a symlink writes
// the link's target, a device node in its place is refused and left alone, --json naming an input
// is refused, and a --json folder fails before any frame is written (DESIGN.md "Errors and bad
// input"; the unit tests are in tests/core/output_check_test.cpp and atomic_file_test.cpp).
#include <sys/stat.h>
#include <sys/sysmacros.h>

#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "shell_run.h"

namespace {

namespace fs = std::filesystem;
using rivulet::test::read_text;
using rivulet::test::run_shell;
using rivulet::test::TempDir;

constexpr const char* kSceneYaml =
    "printf 'seed: 1\\npane: { width_m: 0.16, height_m: 0.09 }\\n' > s.yaml\n";

TEST(OutputSafety, JsonThroughASymlinkWritesItsTarget) {
  const TempDir dir("json-link");
  const auto r = run_shell(std::string(kSceneYaml) +
                               "echo keep > real.json\nln -s real.json link.json\n"
                               "rivulet -q --json link.json info s.yaml",
                           dir.path());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(fs::is_symlink(dir.path() / "link.json"));
  EXPECT_NE(read_text(dir.path() / "real.json").find("\"command\": \"info\""), std::string::npos)
      << read_text(dir.path() / "real.json");
}

TEST(OutputSafety, ADeviceNodeInThePlaceOfAnOutputIsRefusedAndKept) {
  const TempDir dir("json-device");
  const fs::path node = dir.path() / "null.json";
  if (::mknod(node.c_str(), S_IFCHR | 0666, makedev(1, 3)) != 0) {
    GTEST_SKIP() << "cannot make a device node here (needs root)";
  }
  const auto r =
      run_shell(std::string(kSceneYaml) + "rivulet -q --json null.json info s.yaml", dir.path());
  EXPECT_NE(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("rivulet ERROR: --json 'null.json' exists and is not a regular file"),
            std::string::npos)
      << r.output;
  EXPECT_TRUE(fs::is_character_file(node));
}

TEST(OutputSafety, JsonNamingAnInputIsRefused) {
  const TempDir dir("json-input");
  const auto r =
      run_shell(std::string(kSceneYaml) + "rivulet -q --json s.yaml info s.yaml", dir.path());
  EXPECT_NE(r.status, 0) << r.output;
  EXPECT_NE(
      r.output.find("rivulet ERROR: --json 's.yaml' would overwrite the input 's.yaml' (files)"),
      std::string::npos)
      << r.output;
  EXPECT_EQ(read_text(dir.path() / "s.yaml"), "seed: 1\npane: { width_m: 0.16, height_m: 0.09 }\n");
}

TEST(OutputSafety, AJsonFolderFailsBeforeAnyFrameIsWritten) {
  const TempDir dir("json-folder");
  const auto r = run_shell(std::string(kSceneYaml) +
                               "mkdir summary\n"
                               "rivulet -q --json summary sim --config s.yaml --frames 1-2 "
                               "--resolution 32x18 --aov a.####.exr",
                           dir.path());
  EXPECT_NE(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("rivulet ERROR: --json 'summary' exists and is not a regular file"),
            std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(dir.path() / "a.0001.exr"));
}

}  // namespace
