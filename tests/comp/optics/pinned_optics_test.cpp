// A pinned pane: plate pixels are traced at their place in the pane's frame and the landing
// point is mapped back onto the plate; dry pixels see themselves exactly.
#include "rivulet/comp/optics/pinned_optics.h"

#include <gtest/gtest.h>

namespace rivulet::comp {
namespace {

// Wet where x < 100 (virtual pixels), seeing 3 pixels to the right.
class ShiftOptics : public DropOptics {
 public:
  DropSample trace(double px, double py) const override {
    DropSample s;
    s.sample_px = Vec2(px, py);
    if (px < 100) {
      s.wet = true;
      s.sample_px.x += 3;
    }
    return s;
  }
};

TEST(PinnedOptics, HalfWidthPinHalvesTheOffsetAndKeepsDryPixels) {
  // The pane on the left half of a 320 x 160 plate (Nuke corners, y up -> y down here).
  const Homography pin =
      Homography::rect_to_quad(320, 160, {Vec2(0, 160), Vec2(160, 160), Vec2(160, 0), Vec2(0, 0)});
  const ShiftOptics inner;
  const PinnedOptics pinned(inner, pin);
  const DropSample wet = pinned.trace(20.5, 70.5);  // virtual (41, 70.5): wet
  EXPECT_TRUE(wet.wet);
  EXPECT_NEAR(wet.sample_px.x, 20.5 + 1.5, 1e-9);
  EXPECT_NEAR(wet.sample_px.y, 70.5, 1e-9);
  const DropSample dry = pinned.trace(60.5, 70.5);  // virtual (121, 70.5): dry
  EXPECT_FALSE(dry.wet);
  EXPECT_EQ(dry.sample_px, Vec2(60.5, 70.5));
}

}  // namespace
}  // namespace rivulet::comp
