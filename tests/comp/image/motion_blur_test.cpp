// Motion blur of the drop layer: a pixel moving N pixels while the shutter is open is spread
// evenly over N pixels along its path, its alpha summed kept; a pixel at rest is unchanged.
#include "rivulet/comp/image/motion_blur.h"

#include <cmath>
#include <cstring>

#include <gtest/gtest.h>

namespace rivulet::comp {
namespace {

// A 64 x 32 image with an opaque white 1-pixel dot at (20, 10) and motion (fu, fv) forward and
// (bu, bv) backward at it, plate pixels, v up.
const io::PixelBox kDotFrame{0, 0, 63, 31};

struct Dot {
  io::Plate image = blank_image(kDotFrame, kDotFrame);
  PlateMotion motion;
  Dot(float fu, float fv, float bu, float bv) {
    float* p = image.pixel(20, 10);
    for (int k = 0; k < 4; ++k) p[k] = 1.0f;
    motion.window = image.data_window;
    motion.vectors.assign(64 * 32 * PlateMotion::kFloats, 0.0f);
    float* m = const_cast<float*>(motion.at(20, 10));
    m[0] = fu;
    m[1] = fv;
    m[3] = bu;
    m[4] = bv;
  }
  double alpha_sum() const {
    double s = 0;
    for (std::size_t i = 3; i < image.rgba.size(); i += 4) s += image.rgba[i];
    return s;
  }
};

TEST(MotionBlur, MovingDotBecomesAStreakAsLongAsItsPathInTheShutter) {
  // 16 px a frame to the right each way; a half-frame shutter covers x - 4 .. x + 4: 8 pixels.
  Dot d(16, 0, -16, 0);
  motion_blur(d.image, d.motion, 0.5);
  EXPECT_NEAR(d.alpha_sum(), 1.0, 1e-5);
  int first = 64, last = -1;
  for (int x = 0; x < 64; ++x) {
    if (d.image.pixel(x, 10)[3] > 1e-4f) {
      first = std::min(first, x);
      last = std::max(last, x);
    }
    EXPECT_EQ(d.image.pixel(x, 9)[3], 0.0f);  // a horizontal path stays in its row
  }
  // Path from pixel coordinate 16.5 to 24.5: pixels 16..24 touched, 8 pixels of coverage.
  EXPECT_EQ(first, 16);
  EXPECT_EQ(last, 24);
  for (int x = 17; x <= 23; ++x) EXPECT_NEAR(d.image.pixel(x, 10)[3], 1.0 / 8, 0.02) << x;
}

TEST(MotionBlur, VIsUpAndBackwardLeadsTheOtherWay) {
  // Moving up 10 px a frame (v = +10), having come from 10 px below (backward v = -10): with a
  // full-frame shutter the streak runs from y + 5 (below) to y - 5 (above), rows 5..15.
  Dot d(0, 10, 0, -10);
  motion_blur(d.image, d.motion, 1.0);
  EXPECT_GT(d.image.pixel(20, 6)[3], 0.05f);
  EXPECT_GT(d.image.pixel(20, 14)[3], 0.05f);
  EXPECT_EQ(d.image.pixel(20, 3)[3], 0.0f);
  EXPECT_EQ(d.image.pixel(20, 17)[3], 0.0f);
  // Only forward motion (a drop that was at rest the frame before): the streak is ahead only.
  Dot ahead(0, 10, 0, 0);
  motion_blur(ahead.image, ahead.motion, 1.0);
  EXPECT_EQ(ahead.image.pixel(20, 12)[3], 0.0f);
  EXPECT_GT(ahead.image.pixel(20, 7)[3], 0.05f);
}

TEST(MotionBlur, RestingPixelsAreUnchangedBitForBit) {
  Dot d(0, 0, 0, 0);
  const io::Plate before = d.image;
  motion_blur(d.image, d.motion, 0.5);
  EXPECT_EQ(0, std::memcmp(before.rgba.data(), d.image.rgba.data(), before.rgba.size() * 4));
}

}  // namespace
}  // namespace rivulet::comp
