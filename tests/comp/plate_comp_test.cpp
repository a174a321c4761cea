// One frame of the comp on an in-memory plate (plate_comp.h): the trail history it names, the
// checks against the AOV header, the holdout mix worked out by hand, and a dry pane giving the
// plate back through the colour round trip.
#include "rivulet/comp/plate_comp.h"

#include <gtest/gtest.h>

#include "comp_fixtures.h"
#include "rivulet/core/error.h"

namespace rivulet::comp {
namespace {

using C = field::AovChannel;

io::AovImage dry_aovs(int w, int h) {
  io::AovImage a;
  a.frame.width = w;
  a.frame.height = h;
  for (C c : {C::Mask, C::Thickness, C::NormalX, C::NormalY, C::Wetness}) {
    a.frame.plane(c).assign(static_cast<std::size_t>(w) * h, 0.0f);
  }
  a.frame.plane(C::NormalZ).assign(static_cast<std::size_t>(w) * h, -1.0f);
  a.header.pane_width_m = 0.2;
  a.header.pane_height_m = 0.1;
  a.header.glass_thickness_m = 0.005;
  return a;
}

TEST(PlateComp, TrailHistoryIsTheFramesBeforeFromTheFirstOnDisk) {
  EXPECT_EQ(trail_history(10, {4, 0.07}, {1, 2, 3, 4, 5, 6, 7, 8, 9, 10}),
            (std::vector<int>{7, 8, 9, 10}));
  EXPECT_EQ(trail_history(2, {4, 0.07}, {1, 2, 3}), (std::vector<int>{1, 2}));
  EXPECT_EQ(trail_history(5, {1, 0.07}, {1, 5}), (std::vector<int>{5}));
  // Frames missing between the first on disk and the frame are still named (the caller says
  // which is missing).
  EXPECT_EQ(trail_history(5, {3, 0.07}, {1, 5}), (std::vector<int>{3, 4, 5}));
}

TEST(PlateComp, FrameWaterRefusesADropsSideOtherThanTheHeaders) {
  const io::AovImage a = dry_aovs(4, 2);
  PlateCompSettings s;
  s.drops_side = sim::DropsSide::Near;
  try {
    frame_water({&a}, s, "a.0001.exr");
    FAIL() << "no error";
  } catch (const ValueError& e) {
    EXPECT_STREQ(e.what(), "drops side near differs from 'a.0001.exr' (rivulet/dropsSide = far)");
  }
  s.drops_side.reset();
  s.glass_thickness_mm = 4;
  EXPECT_THROW(frame_water({&a}, s, "a.0001.exr"), ValueError);
  s.glass_thickness_mm = 5;
  EXPECT_NO_THROW(frame_water({&a}, s, "a.0001.exr"));
}

TEST(PlateComp, HoldoutMixesThePlateBackByItsAlpha) {
  const io::Plate plate = testing::gradient_plate(4, 2);
  CompResult r;
  r.beauty = blank_image(plate.display_window, plate.data_window);
  for (float& v : r.beauty.rgba) v = 1.0f;
  r.drops = r.beauty;
  r.stmap.assign(8 * 2, 0.0f);
  io::Plate holdout = blank_image(plate.display_window, {0, 0, 1, 1});  // columns 0-1 only
  holdout.pixel(0, 0)[3] = 1.0f;
  holdout.pixel(1, 0)[3] = 0.25f;
  LayerSet layers;
  layers.drops = layers.stmap = true;
  apply_holdout(r, plate, holdout, layers);
  // Alpha 1: the plate, no drops, the identity map (s = (x + 0.5) / 4, t = 1 - (y + 0.5) / 2).
  for (int k = 0; k < 4; ++k) EXPECT_EQ(r.beauty.pixel(0, 0)[k], plate.pixel(0, 0)[k]);
  EXPECT_EQ(r.drops.pixel(0, 0)[3], 0.0f);
  EXPECT_FLOAT_EQ(r.stmap[0], 0.125f);
  EXPECT_FLOAT_EQ(r.stmap[1], 0.75f);
  // Alpha 1/4: a quarter of the plate (red 0.375 at x = 1) and three quarters of the comp.
  EXPECT_FLOAT_EQ(r.beauty.pixel(1, 0)[0], 0.25f * 0.375f + 0.75f);
  EXPECT_FLOAT_EQ(r.drops.pixel(1, 0)[0], 0.75f);
  EXPECT_FLOAT_EQ(r.stmap[2], 0.25f * 0.375f);
  // Outside the holdout's data window, and where its alpha is 0: the comp.
  EXPECT_EQ(r.beauty.pixel(3, 1)[0], 1.0f);
  EXPECT_EQ(r.beauty.pixel(0, 1)[0], 1.0f);
}

TEST(PlateComp, DryPaneGivesThePlateBackInItsOwnSpace) {
  const color::ColorSystem colors = color::ColorSystem::load();
  io::Plate plate = testing::gradient_plate(40, 20);
  const io::AovImage a = dry_aovs(40, 20);
  const PlateCompSettings s;
  const WaterField water = frame_water({&a}, s, "dry.exr");
  const CompResult r =
      composite_plate_in(plate, colors, "ACEScg", ColorTarget{}, water, a.header, s);
  ASSERT_EQ(r.beauty.data_window, plate.data_window);
  for (std::size_t i = 0; i < plate.rgba.size(); ++i) EXPECT_EQ(r.beauty.rgba[i], plate.rgba[i]);
  // Through the sRGB encoding and back: within float rounding of the round trip.
  const CompResult srgb =
      composite_plate_in(plate, colors, "sRGB - Texture", ColorTarget{}, water, a.header, s);
  for (std::size_t i = 0; i < plate.rgba.size(); ++i) {
    EXPECT_NEAR(srgb.beauty.rgba[i], plate.rgba[i], 2e-6f) << i;
  }
  EXPECT_THROW(composite_plate_in(plate, colors, "ACEScgg", ColorTarget{}, water, a.header, s),
               ColorError);
}

}  // namespace
}  // namespace rivulet::comp
