// Tests of progress output: the exact plain lines for logs, the terminal bar with its ETA
// (driven by a fake clock), and silence when quiet.
#include "rivulet/core/progress.h"

#include <sstream>

#include <gtest/gtest.h>

namespace rivulet::core {
namespace {

TEST(Progress, PlainLinesWhenNotATerminal) {
  std::ostringstream out;
  {
    Progress progress("frame", 3, false, out, false);
    progress.step("1001");
    progress.step();
    progress.step("1003");
    progress.finish();
    EXPECT_EQ(progress.done(), 3);
  }
  EXPECT_EQ(out.str(), "frame 1/3 1001\nframe 2/3\nframe 3/3 1003\n");
}

// The farm-log line: command, frame, position, seconds, output (the form `rivulet farm task`
// prints too), and a note on a line of its own.
TEST(Progress, FrameLinesNameTheCommandFrameSecondsAndOutput) {
  std::ostringstream out;
  double now = 10;
  Progress progress("frame", 2, false, out, false, [&] { return now; });
  progress.set_command("sim");
  progress.note("preroll 1-1000 (1000 frames)");
  now = 10.5;
  progress.frame_done(1001, "out/drops.1001.exr");  // 0.5 s since the start
  progress.frame_done(1002, "", 1.25);
  EXPECT_EQ(out.str(),
            "rivulet sim: preroll 1-1000 (1000 frames)\n"
            "rivulet sim: frame 1001 (1/2) 0.50 s out/drops.1001.exr\n"
            "rivulet sim: frame 1002 (2/2) 1.25 s\n");
}

TEST(Progress, FrameLinesOnATerminalAreBarSteps) {
  std::ostringstream out;
  double now = 0;
  Progress progress("frame", 2, false, out, true, [&] { return now; });
  progress.set_command("comp");
  now = 1;
  progress.frame_done(7, "w.0007.exr");
  EXPECT_EQ(out.str(),
            "\rrivulet comp: frame [###############---------------] 1/2  50% ETA 0:01 7\x1b[K");
  out.str("");
  progress.note("detail");
  EXPECT_EQ(out.str(),
            "\r\x1b[Krivulet comp: detail\n"
            "\rrivulet comp: frame [###############---------------] 1/2  50% ETA 0:01 7\x1b[K");
}

TEST(Progress, QuietFrameLinesAndNotesWriteNothing) {
  std::ostringstream out;
  Progress progress("frame", 2, true, out, false);
  progress.set_command("sim");
  progress.note("preroll 1-10");
  progress.frame_done(11, "a.exr", 0.1);
  EXPECT_EQ(out.str(), "");
  EXPECT_EQ(progress.done(), 1);
}

TEST(Progress, PlainLinesWithoutATotal) {
  std::ostringstream out;
  Progress progress("plate", 0, false, out, false);
  progress.step();
  progress.step("b.exr");
  EXPECT_EQ(out.str(), "plate 1\nplate 2 b.exr\n");
}

TEST(Progress, QuietWritesNothing) {
  std::ostringstream out;
  {
    Progress plain("frame", 2, true, out, false);
    plain.step();
    Progress bar("frame", 2, true, out, true);
    bar.step();
    bar.finish();
  }
  EXPECT_EQ(out.str(), "");
}

TEST(Progress, TerminalBarWithEta) {
  std::ostringstream out;
  double now = 100;
  Progress progress("frame", 4, false, out, true, [&] { return now; });
  now = 110;  // 10 s for the first of 4 frames: 30 s to go
  progress.step("1001");
  EXPECT_EQ(out.str(), "\rframe [#######-----------------------] 1/4  25% ETA 0:30 1001\x1b[K");
  out.str("");
  now = 110.05;  // too soon after the last redraw: nothing drawn
  progress.step();
  EXPECT_EQ(out.str(), "");
  now = 120;
  progress.step();
  now = 130;
  progress.step();  // the last step always draws
  progress.finish();
  EXPECT_EQ(out.str(),
            "\rframe [######################--------] 3/4  75% ETA 0:07\x1b[K"  // 20 / 3 s
            "\rframe [##############################] 4/4 100% in 0:30\x1b[K\n");
}

TEST(Progress, FinishDrawsWhatWasNotDrawn) {
  std::ostringstream out;
  double now = 0;
  Progress progress("frame", 10, false, out, true, [&] { return now; });
  now = 1;
  progress.step();
  out.str("");
  progress.step("b");  // within the redraw interval
  EXPECT_EQ(out.str(), "");
  now = 2;
  progress.finish();
  EXPECT_EQ(out.str(), "\rframe [######------------------------] 2/10  20% in 0:02 b\x1b[K\n");
}

TEST(Progress, StepsAfterFinishAreIgnored) {
  std::ostringstream out;
  Progress progress("frame", 2, false, out, false);
  progress.step();
  progress.finish();
  progress.step();
  EXPECT_EQ(out.str(), "frame 1/2\n");
  EXPECT_EQ(progress.done(), 1);
}

TEST(FormatDuration, MinutesAndHours) {
  EXPECT_EQ(format_duration(0), "0:00");
  EXPECT_EQ(format_duration(7.4), "0:07");
  EXPECT_EQ(format_duration(725), "12:05");
  EXPECT_EQ(format_duration(3723), "1:02:03");
  EXPECT_EQ(format_duration(-5), "0:00");
}

}  // namespace
}  // namespace rivulet::core
