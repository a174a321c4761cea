// The plan of a comp job (comp_plan.cpp): every error a user can cause is named before the first
// frame is rendered: frame ranges, missing frames (for the trails too), corner-pin frames,
// contradictory options, outputs naming inputs.
#include "rivulet/comp/comp_plan.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "comp/comp_job_fixture.h"
#include "error_text.h"
#include "rivulet/core/error.h"
#include "rivulet/core/output_check.h"

namespace rivulet::comp {
namespace {

namespace fs = std::filesystem;
using testing::CompJobTest;

TEST(CompPlan, TrailFramesAreTheLastNOnDisk) {
  EXPECT_EQ(trail_frames(5, TrailOptions{3, 0.1}, {1, 2, 3, 4, 5}), (std::vector<int>{3, 4, 5}));
  EXPECT_EQ(trail_frames(2, TrailOptions{3, 0.1}, {1, 2, 3}), (std::vector<int>{1, 2}));
  EXPECT_EQ(trail_frames(4, TrailOptions{1, 0.1}, {1, 2, 3, 4}), (std::vector<int>{4}));
}

TEST_F(CompJobTest, CornerPinMissingFrameIsNamedBeforeRendering) {
  write_plates(path("plate.####.exr"), 1, 3);
  write_aovs(path("a.####.exr"), 1, 3);
  std::ofstream(path("pin.txt")) << "1 0 0 320 0 320 160 0 160\n3 0 0 320 0 320 160 0 160\n";
  CompJob j = job(path("a.####.exr"), path("o.####.exr"), "1-3");
  j.corner_pin = path("pin.txt");
  EXPECT_THAT([&] { plan_comp_job(j); },
              ::testing::ThrowsMessage<FrameError>(::testing::AllOf(
                  ::testing::HasSubstr(path("pin.txt")), ::testing::HasSubstr("frame 2"))));
}

TEST_F(CompJobTest, FrameRangeMismatchNamesBoth) {
  write_plates(path("plate.####.exr"), 1, 3);
  write_aovs(path("a.####.exr"), 2, 5);
  EXPECT_THAT([&] { plan_comp_job(job(path("a.####.exr"), path("o.####.exr"), "1-5")); },
              ::testing::ThrowsMessage<FrameError>(::testing::AllOf(
                  ::testing::HasSubstr("plate '" + path("plate.####.exr") + "' has frames 1-3"),
                  ::testing::HasSubstr("AOVs '" + path("a.####.exr") + "' have frames 2-5"))));
}

TEST_F(CompJobTest, MissingAovFrameIsNamed) {
  write_plates(path("plate.####.exr"), 1, 5);
  write_aovs(path("a.####.exr"), 1, 5);
  fs::remove(path("a.0003.exr"));
  EXPECT_THAT([&] { plan_comp_job(job(path("a.####.exr"), path("o.####.exr"), "1-5")); },
              ::testing::ThrowsMessage<FrameError>(
                  ::testing::HasSubstr("AOV frame 3 is missing: '" + path("a.0003.exr") + "'")));
  // Frame 4 alone needs frame 3 for its trails.
  EXPECT_THAT([&] { plan_comp_job(job(path("a.####.exr"), path("o.####.exr"), "4")); },
              ::testing::ThrowsMessage<FrameError>(
                  ::testing::HasSubstr("AOV frame 3 (for the trails of frame 4) is missing")));
}

TEST_F(CompJobTest, ContradictoryOrSilentOptionsAreRefused) {
  const std::string aov = path("a.####.exr"), out = path("o.####.exr");
  CompJob j = job(aov, out, "1");
  j.out_color.view = "ACES 1.0 - SDR Video";
  EXPECT_EQ(test::error_text<UsageError>([&] { plan_comp_job(j); }), "--view needs --display");
  j.out_color.display = "sRGB";
  j.out_color.colorspace = "ACEScg";
  EXPECT_EQ(test::error_text<UsageError>([&] { plan_comp_job(j); }),
            "--display/--view and --out-colorspace both choose the output's colours: give one");
  j = job(aov, out, "1");
  j.look.fog = std::nan("");
  EXPECT_EQ(test::error_text<UsageError>([&] { plan_comp_job(j); }),
            "--fog nan: expected a density from 0 to 1");
  EXPECT_EQ(test::error_text<FrameError>([&] { plan_comp_job(job(aov, out, "1,1,2,1")); }),
            "--frames '1,1,2,1' names frame 1 more than once (each frame is rendered once)");
}

TEST_F(CompJobTest, OutputNamingAnInputIsRefused) {
  write_plates(path("plate.####.exr"), 1, 1);
  write_aovs(path("a.####.exr"), 1, 1);
  EXPECT_EQ(test::error_text<core::OutputError>(
                [&] { plan_comp_job(job(path("a.####.exr"), path("a.####.exr"), "1")); }),
            "--out '" + path("a.0001.exr") + "' would overwrite the input '" + path("a.0001.exr") +
                "' (--aov)");
}

TEST_F(CompJobTest, JsonNamingAnInputIsRefusedBeforeWork) {
  write_plates(path("plate.####.exr"), 1, 1);
  write_aovs(path("a.####.exr"), 1, 1);
  std::ofstream(path("pin.txt")) << "1 0 0 320 0 320 160 0 160\n";
  CompJob j = job(path("a.####.exr"), path("o.####.exr"), "1");
  j.corner_pin = path("pin.txt");
  j.json = path("pin.txt");
  EXPECT_EQ(test::error_text<core::OutputError>([&] { plan_comp_job(j); }),
            "--json '" + path("pin.txt") + "' would overwrite the input '" + path("pin.txt") +
                "' (--corner-pin)");
}

}  // namespace
}  // namespace rivulet::comp
