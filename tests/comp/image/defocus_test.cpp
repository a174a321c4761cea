// Defocus blur: two box passes each way make a separable tent kernel. For a diameter of 8 px the
// box half-width is r = round(8 / 4) = 2, so the tent spans 4r + 1 = 9 pixels per axis with
// weights (2r + 1 - |k|) / (2r + 1)^2 = (5 - |k|) / 25, and its area is 1.
#include "rivulet/comp/image/defocus.h"

#include <cmath>

#include <gtest/gtest.h>

namespace rivulet::comp {
namespace {

io::Plate impulse(int size, float value) {
  io::Plate img = blank_image({0, 0, size - 1, size - 1}, {0, 0, size - 1, size - 1});
  float* p = img.pixel(size / 2, size / 2);
  for (int k = 0; k < 4; ++k) p[k] = value;
  return img;
}

double tent(int k) {
  return std::abs(k) > 4 ? 0.0 : (5.0 - std::abs(k)) / 25.0;
}

TEST(Defocus, ImpulseSpreadsIntoTheSeparableTentOfTheDiameter) {
  io::Plate img = impulse(31, 1.0f);
  defocus_blur(img, 8.0);
  for (int dy = -6; dy <= 6; ++dy) {
    for (int dx = -6; dx <= 6; ++dx) {
      const float* p = img.pixel(15 + dx, 15 + dy);
      EXPECT_NEAR(p[0], tent(dx) * tent(dy), 1e-7) << dx << "," << dy;
      EXPECT_NEAR(p[3], tent(dx) * tent(dy), 1e-7) << dx << "," << dy;
    }
  }
  EXPECT_NEAR(img.pixel(15, 15)[1], 1.0 / 25, 1e-7);  // the peak, (1 / (2r + 1))^2
}

TEST(Defocus, KernelAreaIsOneSoAnInteriorImpulseKeepsItsSum) {
  io::Plate img = impulse(41, 2.0f);
  defocus_blur(img, 13.0);  // r = round(3.25) = 3
  double sum = 0;
  for (std::size_t i = 0; i < img.rgba.size(); i += 4) sum += img.rgba[i];
  EXPECT_NEAR(sum, 2.0, 1e-5);
  EXPECT_NEAR(img.pixel(20, 20)[0], 2.0 / 49, 1e-6);  // 2 / (2r + 1)^2
  EXPECT_EQ(img.pixel(20 + 7, 20)[0], 0.0f);          // outside 4r + 1 = 13 pixels
}

TEST(Defocus, BelowOnePixelIsANoOp) {
  io::Plate img = impulse(9, 1.0f);
  const std::vector<float> before = img.rgba;
  defocus_blur(img, 0.9);
  EXPECT_EQ(img.rgba, before);
}

TEST(Defocus, BeyondTheDataWindowCountsAsTransparentBlack) {
  // A constant image of 1 blurred with r = 1 (diameter 4). Per axis the first box gives 2/3 at
  // the edge (one of its three samples is outside) and 1 inside, the second (0 + 2/3 + 1) / 3;
  // the kernel is separable, so the corner is that squared.
  io::Plate img = blank_image({0, 0, 15, 15}, {0, 0, 15, 15});
  std::fill(img.rgba.begin(), img.rgba.end(), 1.0f);
  defocus_blur(img, 4.0);
  const double edge = (2.0 / 3 + 1) / 3;
  EXPECT_NEAR(img.pixel(0, 0)[0], edge * edge, 1e-6);
  EXPECT_NEAR(img.pixel(8, 8)[0], 1.0, 1e-6);
}

}  // namespace
}  // namespace rivulet::comp
