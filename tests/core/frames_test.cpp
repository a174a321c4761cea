// Tests of oiiotool's frame-list grammar (every form and the errors) and of frame patterns:
// expansion with Nuke's one-digit-per-# padding, printf and @ tokens, and frames found on disk.
#include "rivulet/core/frames.h"

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <unistd.h>

#include "error_text.h"
#include "rivulet/core/error.h"

namespace rivulet::core {
namespace {

using Frames = std::vector<int>;

std::string frame_error(const std::string& text) {
  return test::error_text<FrameError>([&] { parse_frame_list(text); });
}

TEST(FrameList, SingleFrames) {
  EXPECT_EQ(parse_frame_list("7"), (Frames{7}));
  EXPECT_EQ(parse_frame_list("-3"), (Frames{-3}));
  EXPECT_EQ(parse_frame_list("0"), (Frames{0}));
}

TEST(FrameList, Ranges) {
  EXPECT_EQ(parse_frame_list("1-5"), (Frames{1, 2, 3, 4, 5}));
  Frames hundred(100);
  for (int i = 0; i < 100; ++i) hundred[i] = i + 1;
  EXPECT_EQ(parse_frame_list("1-100"), hundred);
  EXPECT_EQ(parse_frame_list("1001-1003"), (Frames{1001, 1002, 1003}));
}

TEST(FrameList, Steps) {
  EXPECT_EQ(parse_frame_list("1-10x2"), (Frames{1, 3, 5, 7, 9}));
  EXPECT_EQ(parse_frame_list("1-10x3"), (Frames{1, 4, 7, 10}));
  EXPECT_EQ(parse_frame_list("1-100x25"), (Frames{1, 26, 51, 76}));
}

TEST(FrameList, ComplementIsWhatTheStepLeavesOut) {
  EXPECT_EQ(parse_frame_list("1-10y3"), (Frames{2, 3, 5, 6, 8, 9}));
  EXPECT_EQ(parse_frame_list("1-6y2"), (Frames{2, 4, 6}));
  EXPECT_EQ(parse_frame_list("1-4y1"), (Frames{}));
}

TEST(FrameList, Reverse) {
  EXPECT_EQ(parse_frame_list("10-1"), (Frames{10, 9, 8, 7, 6, 5, 4, 3, 2, 1}));
  EXPECT_EQ(parse_frame_list("10-1x3"), (Frames{10, 7, 4, 1}));
  // oiiotool: a negative step on an increasing range counts down from its end.
  EXPECT_EQ(parse_frame_list("1-10x-4"), (Frames{10, 6, 2}));
}

TEST(FrameList, NegativeFrames) {
  EXPECT_EQ(parse_frame_list("-5--2"), (Frames{-5, -4, -3, -2}));
  EXPECT_EQ(parse_frame_list("-2-1"), (Frames{-2, -1, 0, 1}));
  EXPECT_EQ(parse_frame_list("2--1"), (Frames{2, 1, 0, -1}));
}

TEST(FrameList, Lists) {
  Frames expected{1, 5};
  for (int f = 10; f <= 20; ++f) expected.push_back(f);
  EXPECT_EQ(parse_frame_list("1,5,10-20"), expected);
  EXPECT_EQ(parse_frame_list("3, 1-3x2 ,3"), (Frames{3, 1, 3, 3}));
}

TEST(FrameList, ErrorsNameTheText) {
  const std::string hint = " (expected N, A-B, A-BxS or A-ByS, e.g. 1-100x2)";
  EXPECT_EQ(frame_error(""), "bad frame list '': no frames given");
  EXPECT_EQ(frame_error("1,,3"), "bad frame list '1,,3': empty item between commas");
  EXPECT_EQ(frame_error("1-5z"), "bad frame list '1-5z': unexpected 'z' in '1-5z'" + hint);
  EXPECT_EQ(frame_error("a-b"), "bad frame list 'a-b': expected a frame number in 'a-b'" + hint);
  EXPECT_EQ(frame_error("1-"),
            "bad frame list '1-': expected a frame number after '-' in '1-'" + hint);
  EXPECT_EQ(frame_error("1-10x"),
            "bad frame list '1-10x': expected a step after 'x' or 'y' in '1-10x'" + hint);
  EXPECT_EQ(frame_error("1-10x0"), "bad frame list '1-10x0': the step is 0 in '1-10x0'" + hint);
  EXPECT_EQ(frame_error("1,2-4x2q"),
            "bad frame list '1,2-4x2q': unexpected 'q' in '2-4x2q'" + hint);
  EXPECT_EQ(frame_error("5x2"), "bad frame list '5x2': unexpected 'x2' in '5x2'" + hint);
  EXPECT_EQ(
      frame_error("1-99999999999"),
      "bad frame list '1-99999999999': frame 99999999999 is too large in '1-99999999999'" + hint);
  EXPECT_EQ(frame_error("0-999999999"),
            "bad frame list '0-999999999': more than 10000000 frames in '0-999999999'" + hint);
}

TEST(FramePattern, HashesAreOneDigitEach) {
  const FramePattern p = FramePattern::parse("beach.####.exr");
  EXPECT_TRUE(p.has_token());
  EXPECT_EQ(p.padding(), 4);
  EXPECT_EQ(p.expand(1), "beach.0001.exr");
  EXPECT_EQ(p.expand(1001), "beach.1001.exr");
  EXPECT_EQ(p.expand(12345), "beach.12345.exr");
  EXPECT_EQ(FramePattern::parse("a.#.exr").expand(7), "a.7.exr");
  EXPECT_EQ(FramePattern::parse("a.#.exr").expand(42), "a.42.exr");
}

TEST(FramePattern, PrintfAndAt) {
  EXPECT_EQ(FramePattern::parse("shots/a.%04d.exr").expand(12), "shots/a.0012.exr");
  EXPECT_EQ(FramePattern::parse("a.%d.exr").expand(12), "a.12.exr");
  EXPECT_EQ(FramePattern::parse("a.%d.exr").padding(), 0);
  EXPECT_EQ(FramePattern::parse("a_@@@.png").expand(5), "a_005.png");
  EXPECT_EQ(FramePattern::parse("a_@.png").expand(5), "a_5.png");
}

TEST(FramePattern, NegativeFramesAsPrintf) {
  EXPECT_EQ(FramePattern::parse("a.####.exr").expand(-5), "a.-005.exr");
  EXPECT_EQ(FramePattern::parse("a.%04d.exr").expand(-5), "a.-005.exr");
  EXPECT_EQ(FramePattern::parse("a.%d.exr").expand(-5), "a.-5.exr");
}

TEST(FramePattern, NoTokenIsASingleFile) {
  const FramePattern p = FramePattern::parse("plates/still.exr");
  EXPECT_FALSE(p.has_token());
  EXPECT_EQ(p.expand(17), "plates/still.exr");
  EXPECT_TRUE(p.frames_on_disk().empty());
  EXPECT_FALSE(FramePattern::parse("100%.exr").has_token());
  EXPECT_FALSE(FramePattern::parse("a.%4d.exr").has_token());  // space padding is not a token
}

TEST(FramePattern, MoreThanOneTokenIsAnError) {
  try {
    FramePattern::parse("a.##.%04d.exr");
    FAIL() << "no error";
  } catch (const FrameError& e) {
    EXPECT_STREQ(e.what(),
                 "frame pattern 'a.##.%04d.exr' has more than one frame token (#, @ or %0Nd)");
  }
}

TEST(FramePattern, FramesOnDisk) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("rivulet-frames-" + std::to_string(getpid()));
  fs::create_directories(dir / "beach.0009.exr");  // a folder, not a frame
  for (const char* name : {"beach.0003.exr", "beach.0001.exr", "beach.1002.exr", "beach.12345.exr",
                           "beach.-005.exr", "beach.1.exr", "beach.00002.exr", "beach.0004.exr.tmp",
                           "beach.abcd.exr", "other.0005.exr"}) {
    std::ofstream(dir / name) << "x";
  }
  const FramePattern p = FramePattern::parse((dir / "beach.####.exr").string());
  EXPECT_EQ(p.frames_on_disk(), (Frames{-5, 1, 3, 1002, 12345}));
  EXPECT_EQ(FramePattern::parse((dir / "beach.%d.exr").string()).frames_on_disk(),
            (Frames{1, 1002, 12345}));  // -005 and 0003 are not how %d writes -5 and 3
  EXPECT_TRUE(FramePattern::parse((dir / "none" / "x.####.exr").string()).frames_on_disk().empty());
  EXPECT_THROW(FramePattern::parse((dir / "v##" / "x.exr").string()).frames_on_disk(), FrameError);
  fs::remove_all(dir);
}

TEST(DescribeFrames, RunsOfConsecutiveFramesBecomeRanges) {
  EXPECT_EQ(describe_frames({}), "none");
  EXPECT_EQ(describe_frames({7}), "7");
  EXPECT_EQ(describe_frames({1, 2, 3, 4, 6, 7, 8}), "1-4,6-8");
  EXPECT_EQ(describe_frames({-2, -1, 0, 5, 9, 10}), "-2-0,5,9-10");
  // The inverse of the grammar where it can be: the text parses back to the same frames.
  EXPECT_EQ(parse_frame_list(describe_frames({1, 3, 4, 5, 10})), (Frames{1, 3, 4, 5, 10}));
}

}  // namespace
}  // namespace rivulet::core
