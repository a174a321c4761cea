// Frames of one comp run checked against each other: AOVs of another pane, drops side, glass or
// sim, a VDB of another sim, plate frames of another format or with other channels.
#include "rivulet/comp/run_consistency.h"

#include <gtest/gtest.h>

#include "error_text.h"
#include "rivulet/core/error.h"

namespace rivulet::comp {
namespace {

io::AovHeader pane_016() {
  io::AovHeader h;
  h.pane_width_m = 0.16;
  h.pane_height_m = 0.09;
  h.drops_side = sim::DropsSide::Far;
  h.glass_thickness_m = 5e-3;
  h.config_hash = "00112233aabbccdd";
  return h;
}

std::string aov_error(const io::AovHeader& second) {
  RunConsistency run;
  run.check_aov(pane_016(), "a.0001.exr");
  run.check_aov(pane_016(), "a.0002.exr");  // the same pane: fine
  return test::error_text<ValueError>([&] { run.check_aov(second, "b.0003.exr"); });
}

TEST(RunConsistency, AovsOfAnotherPaneSideGlassOrSimAreNamed) {
  io::AovHeader wide = pane_016();
  wide.pane_width_m = 0.32;
  wide.pane_height_m = 0.18;
  EXPECT_EQ(aov_error(wide),
            "AOV 'b.0003.exr': rivulet/paneSize 0.32 x 0.18 m differs from 0.16 x 0.09 m in "
            "'a.0001.exr' (the frames of one run come from one sim)");
  io::AovHeader near = pane_016();
  near.drops_side = sim::DropsSide::Near;
  EXPECT_EQ(aov_error(near),
            "AOV 'b.0003.exr': rivulet/dropsSide near differs from far in 'a.0001.exr' (the "
            "frames of one run come from one sim)");
  io::AovHeader thin = pane_016();
  thin.glass_thickness_m = 3e-3;
  EXPECT_EQ(aov_error(thin),
            "AOV 'b.0003.exr': rivulet/glassThickness 3 mm differs from 5 mm in 'a.0001.exr' (the "
            "frames of one run come from one sim)");
  io::AovHeader other = pane_016();
  other.config_hash = "ffffffffffffffff";
  EXPECT_EQ(aov_error(other),
            "AOV 'b.0003.exr': rivulet/configHash 'ffffffffffffffff' differs from "
            "'00112233aabbccdd' in 'a.0001.exr' (the frames of one run come from one sim)");
  EXPECT_EQ(aov_error(pane_016()), "no error");
}

TEST(RunConsistency, AVdbOfAnotherSimIsNamed) {
  RunConsistency run;
  run.check_aov(pane_016(), "a.0001.exr");
  run.check_vdb("00112233aabbccdd", "v.0001.vdb");
  run.check_vdb("", "v.0001.vdb");  // a VDB without the attribute: nothing to compare
  EXPECT_EQ(test::error_text<ValueError>([&] { run.check_vdb("0123012301230123", "v.0002.vdb"); }),
            "VDB 'v.0002.vdb': rivulet/configHash '0123012301230123' differs from "
            "'00112233aabbccdd' in 'a.0001.exr' (the frames of one run come from one sim)");
}

io::Plate plate(int frame, int width, std::vector<std::string> channels) {
  io::Plate p;
  p.frame = frame;
  p.path = "p." + std::to_string(frame) + ".exr";
  p.display_window = {0, 0, width - 1, width / 2 - 1};
  p.data_window = p.display_window;
  p.source_channels = std::move(channels);
  return p;
}

TEST(RunConsistency, PlateFramesOfAnotherFormatOrChannelsAreNamed) {
  RunConsistency run;
  run.check_plate(plate(1, 320, {"R", "G", "B"}));
  run.check_plate(plate(2, 320, {"R", "G", "B"}));
  EXPECT_EQ(test::error_text<ValueError>([&] {
              run.check_plate(plate(3, 640, {"R", "G", "B"}));
            }),
            "plate frame 3 'p.3.exr': display window (0 0) - (639 319) differs from (0 0) - (319 "
            "159) of frame 1 'p.1.exr' (every plate frame of a run has one format)");
  EXPECT_EQ(test::error_text<ValueError>([&] {
              run.check_plate(plate(4, 320, {"Y", "Y", "Y"}));
            }),
            "plate frame 4 'p.4.exr': channels Y,Y,Y differ from R,G,B of frame 1 'p.1.exr' (every "
            "plate frame of a run has the same channels)");
}

}  // namespace
}  // namespace rivulet::comp
