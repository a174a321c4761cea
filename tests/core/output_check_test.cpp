// Tests of the one output check: an output naming an input (by path, another spelling, a
// symlink, a hard link), two options writing one file, --no-clobber, a FIFO or folder in the
// place of an output, an unwritable folder, patterns expanded per frame, and the exact messages.
#include "rivulet/core/output_check.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "config_test_util.h"
#include "error_text.h"

namespace rivulet::core {
namespace {

namespace fs = std::filesystem;
using test::TempDir;

std::string check_text(const RunFiles& files, OutputPolicy policy = {}) {
  return rivulet::test::error_text<OutputError>([&] { files.check(policy); });
}

TEST(OutputCheck, AnOutputNamingAnInputIsRefusedWhateverTheSpelling) {
  TempDir dir;
  const std::string config = dir.write("c.yaml", "seed: 1\n");
  RunFiles direct;
  direct.input("--config", config).output("--json", config);
  EXPECT_EQ(check_text(direct),
            "--json '" + config + "' would overwrite the input '" + config + "' (--config)");
  const std::string other = dir.str() + "/sub/../c.yaml";
  fs::create_directories(dir.str() + "/sub");
  RunFiles spelled;
  spelled.input("--config", config).output("--aov", other);
  EXPECT_EQ(check_text(spelled),
            "--aov '" + other + "' would overwrite the input '" + config + "' (--config)");
  const std::string link = dir.str() + "/link.yaml", hard = dir.str() + "/hard.yaml";
  fs::create_symlink(config, link);
  fs::create_hard_link(config, hard);
  RunFiles linked;
  linked.input("--config", config).output("--points", link);
  EXPECT_EQ(check_text(linked),
            "--points '" + link + "' would overwrite the input '" + config + "' (--config)");
  RunFiles hard_linked;
  hard_linked.input("--config", config).output("--points", hard);
  EXPECT_EQ(check_text(hard_linked),
            "--points '" + hard + "' would overwrite the input '" + config + "' (--config)");
}

TEST(OutputCheck, PatternsAreExpandedForEveryFrame) {
  TempDir dir;
  dir.write("p.0003.exr", "x");
  const std::string first = dir.str() + "/p.0001.exr";  // not on disk yet, but read as frame 1
  RunFiles files;
  files.input("--plate", FramePattern::parse(dir.str() + "/p.####.exr"), {1, 2, 3});
  files.output("--out", FramePattern::parse(dir.str() + "/p.%04d.exr"), {1, 2, 3});
  EXPECT_EQ(check_text(files),
            "--out '" + first + "' would overwrite the input '" + first + "' (--plate)");
  RunFiles other_frames;  // frame 3 of the plate is not read: nothing overwritten
  other_frames.input("--plate", FramePattern::parse(dir.str() + "/p.####.exr"), {1, 2});
  other_frames.output("--out", FramePattern::parse(dir.str() + "/p.%04d.exr"), {5, 6});
  EXPECT_EQ(check_text(other_frames), "no error");
  EXPECT_EQ(other_frames.outputs().front().paths(),
            (std::vector<std::string>{dir.str() + "/p.0005.exr", dir.str() + "/p.0006.exr"}));
}

TEST(OutputCheck, TwoOutputsOfOneRunMayNotShareAFile) {
  TempDir dir;
  const std::string out = dir.str() + "/x.0001.exr";
  RunFiles files;
  files.output("--aov", FramePattern::parse(dir.str() + "/x.####.exr"), {1});
  files.output("--vdb", out);
  EXPECT_EQ(check_text(files),
            "--vdb '" + out + "' is also written by --aov (each output needs its own file)");
}

TEST(OutputCheck, NoClobberRefusesAnExistingOutputAndOtherwiseItIsOverwritten) {
  TempDir dir;
  const std::string out = dir.write("a.0002.exr", "keep me");
  RunFiles files;
  files.output("--aov", FramePattern::parse(dir.str() + "/a.####.exr"), {1, 2});
  EXPECT_EQ(check_text(files, {true}), "--aov '" + out + "' exists and --no-clobber is given");
  EXPECT_EQ(check_text(files, {false}), "no error");
}

TEST(OutputCheck, NoClobberClaimsEachOutputSoThatASecondRunIsRefused) {
  TempDir dir;
  const std::string pattern = dir.str() + "/a.####.exr";
  const std::string lock = no_clobber_lock_path(pattern);
  EXPECT_EQ(lock, dir.str() + "/.a.####.exr.rivulet-lock");
  // Another run holding the claim: flock() locks belong to an open file, so this open is as
  // foreign to check() as another process's.
  const int other = ::open(lock.c_str(), O_RDWR | O_CREAT, 0644);
  ASSERT_GE(other, 0);
  ASSERT_EQ(::flock(other, LOCK_EX | LOCK_NB), 0);
  RunFiles files;
  files.output("--out", FramePattern::parse(pattern), {1, 2});
  EXPECT_EQ(check_text(files, {true}),
            "--out '" + pattern + "' is being written by another run (--no-clobber)");
  EXPECT_EQ(check_text(files, {false}), "no error");  // overwriting runs do not claim
  ::close(other);
  EXPECT_EQ(check_text(files, {true}), "no error");  // let go: this run claims it
  EXPECT_EQ(check_text(files, {true}), "no error");  // a second check of the same run
}

TEST(OutputCheck, AFolderOrFifoInThePlaceOfAnOutputIsRefused) {
  TempDir dir;
  const std::string fifo = dir.str() + "/s.json";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  RunFiles files;
  files.output("--json", fifo);
  EXPECT_EQ(check_text(files), "--json '" + fifo + "' exists and is not a regular file");
  RunFiles folder;
  folder.output("--json", dir.str());
  EXPECT_EQ(check_text(folder), "--json '" + dir.str() + "' exists and is not a regular file");
}

TEST(OutputCheck, MakesOutputFoldersAndRefusesUnwritableOnes) {
  TempDir dir;
  RunFiles files;
  files.output("--out", dir.str() + "/new/deeper/a.exr");
  EXPECT_EQ(check_text(files), "no error");
  EXPECT_TRUE(fs::is_directory(dir.str() + "/new/deeper"));
  EXPECT_TRUE(fs::is_empty(dir.str() + "/new/deeper"));  // the probe is gone
  const std::string file = dir.write("file.txt", "x");   // a file where a folder should be
  RunFiles blocked;
  blocked.output("--out", file + "/a.exr");
  EXPECT_EQ(check_text(blocked), "--out: cannot write '" + file +
                                     "/a.exr': cannot create folder '" + file +
                                     "': Not a directory");
  if (::geteuid() == 0) GTEST_SKIP() << "root writes into read-only folders";
  const std::string locked = dir.str() + "/locked";
  fs::create_directories(locked);
  fs::permissions(locked, fs::perms::owner_read | fs::perms::owner_exec);
  RunFiles refused;
  refused.output("--out", locked + "/a.exr");
  EXPECT_EQ(check_text(refused), "--out: cannot write '" + locked + "/a.exr': folder '" + locked +
                                     "' is not writable (Permission denied)");
  fs::permissions(locked, fs::perms::owner_all);
}

TEST(OutputCheck, AnOutputPatternNeedsATokenForManyFrames) {
  EXPECT_EQ(rivulet::test::error_text<OutputError>([] { output_pattern("--out", "a.exr", 3); }),
            "--out 'a.exr' has no frame token (####, %04d or @) but 3 frames are written");
  EXPECT_EQ(output_pattern("--out", "a.exr", 1).expand(7), "a.exr");
  EXPECT_EQ(output_pattern("--out", "a.##.exr", 3).expand(7), "a.07.exr");
}

TEST(OutputCheck, EmptyPathsStandForOptionsNotGiven) {
  RunFiles files;
  files.input("--resume", "").output("--json", "");
  EXPECT_TRUE(files.inputs().empty());
  EXPECT_TRUE(files.outputs().empty());
  EXPECT_EQ(check_text(files), "no error");
}

}  // namespace
}  // namespace rivulet::core
