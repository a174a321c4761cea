// The AOVs' motion (AOV pixels) mapped into plate pixels: an AOV raster half the plate's size
// doubles the vectors, and a corner pin scales them as it scales the pane.
#include "rivulet/comp/motion_vectors.h"

#include <gtest/gtest.h>

#include "comp/comp_fixtures.h"

namespace rivulet::comp {
namespace {

using testing::glass;

// A 40 x 20 AOV raster of a 0.4 x 0.2 m pane where every texel moves (3, -2) forward and
// (-3, 2) backward, with coverage 1.
PaneMotion uniform_motion() {
  PaneMotion m;
  m.width = 40;
  m.height = 20;
  m.pane_width_m = 0.4;
  m.pane_height_m = 0.2;
  const std::size_t n = 40 * 20;
  m.forward_u.assign(n, 3.0f);
  m.forward_v.assign(n, -2.0f);
  m.backward_u.assign(n, -3.0f);
  m.backward_v.assign(n, 2.0f);
  m.coverage.assign(n, 1.0f);
  return m;
}

TEST(MotionVectors, AovPixelsBecomePlatePixels) {
  // The pane spans an 80 x 40 plate: 2 plate pixels per AOV pixel.
  const PaneGeometry geometry(80, 40, glass(0.4, 0.2), CameraSpec{});
  const io::PixelBox display{0, 0, 79, 39};
  const PlateMotion pm = plate_motion(uniform_motion(), geometry, display, display);
  for (const auto& [x, y] : {std::pair{0, 0}, std::pair{40, 20}, std::pair{79, 39}}) {
    const float* v = pm.at(x, y);
    EXPECT_NEAR(v[0], 6.0f, 1e-4) << x;
    EXPECT_NEAR(v[1], -4.0f, 1e-4) << x;
    EXPECT_EQ(v[2], 1.0f);
    EXPECT_NEAR(v[3], -6.0f, 1e-4) << x;
    EXPECT_NEAR(v[4], 4.0f, 1e-4) << x;
  }
}

TEST(MotionVectors, ThroughACornerPinTheVectorsScaleWithThePane) {
  // The pane's frame (80 x 40) pinned into the plate at half size: vectors halve.
  const PaneGeometry geometry(80, 40, glass(0.4, 0.2), CameraSpec{}, FitMode::Stretch);
  // Corners BL, BR, TR, TL of the 80 x 40 frame (y down) onto a 40 x 20 box at (10, 5).
  const Homography half =
      Homography::rect_to_quad(80, 40, {Vec2(10, 25), Vec2(50, 25), Vec2(50, 5), Vec2(10, 5)});
  const io::PixelBox display{0, 0, 79, 39};
  const PlateMotion pm = plate_motion(uniform_motion(), geometry, display, display, &half);
  const float* v = pm.at(30, 15);
  EXPECT_NEAR(v[0], 3.0f, 1e-3);
  EXPECT_NEAR(v[1], -2.0f, 1e-3);
  // Outside the pinned pane there is no water: no motion.
  EXPECT_EQ(pm.at(2, 2)[0], 0.0f);
  EXPECT_EQ(pm.at(2, 2)[2], 0.0f);
}

}  // namespace
}  // namespace rivulet::comp
