// fBm gradient noise: zero on the lattice (every octave's lattice holds the integer points),
// octaves that land on lattice points add nothing but their weight in the normalisation, the
// same value for the same seed, other values for another, and the stated range.
#include "rivulet/comp/image/fbm_noise.h"

#include <cmath>

#include <gtest/gtest.h>

namespace rivulet::comp {
namespace {

TEST(FbmNoise, IsZeroOnTheLattice) {
  for (const auto& [x, y] : {std::pair{0.0, 0.0}, std::pair{3.0, -7.0}, std::pair{-12.0, 40.0}}) {
    const Imath::V2f n = fbm2(x, y, 5);
    EXPECT_EQ(n.x, 0.0f) << x << "," << y;
    EXPECT_EQ(n.y, 0.0f) << x << "," << y;
  }
}

TEST(FbmNoise, OctavesOnTheLatticeOnlyNormalise) {
  // At (0.5, 2) octave 0 samples (0.5, 2); octaves 1 and 2 sample (1, 4) and (2, 8), lattice
  // points where the noise is 0. With gain 0.5 the sum is n0 / (1 + 0.5 + 0.25).
  const Imath::V2f one = fbm2(0.5, 2.0, 9, 1);
  const Imath::V2f three = fbm2(0.5, 2.0, 9, 3, 0.5);
  ASSERT_GT(std::abs(one.x) + std::abs(one.y), 1e-4f);
  EXPECT_NEAR(three.x, one.x / 1.75, 1e-6);
  EXPECT_NEAR(three.y, one.y / 1.75, 1e-6);
}

TEST(FbmNoise, SameSeedSameValueOtherSeedOtherValue) {
  const Imath::V2f a = fbm2(1.37, 2.71, 17), b = fbm2(1.37, 2.71, 17), c = fbm2(1.37, 2.71, 18);
  EXPECT_EQ(a.x, b.x);
  EXPECT_EQ(a.y, b.y);
  EXPECT_TRUE(a.x != c.x || a.y != c.y);
}

TEST(FbmNoise, StaysInRangeHasBothSignsAndTwoIndependentChannels) {
  float lo = 1, hi = -1;
  double xy = 0, xx = 0, yy = 0;
  for (int j = 0; j < 100; ++j) {
    for (int i = 0; i < 100; ++i) {
      const Imath::V2f n = fbm2(i * 0.173, j * 0.219, 3);
      lo = std::min({lo, n.x, n.y});
      hi = std::max({hi, n.x, n.y});
      xy += n.x * n.y;
      xx += n.x * n.x;
      yy += n.y * n.y;
    }
  }
  EXPECT_GE(lo, -1.0f);
  EXPECT_LE(hi, 1.0f);
  EXPECT_LT(lo, -0.2f);
  EXPECT_GT(hi, 0.2f);
  EXPECT_LT(std::abs(xy / std::sqrt(xx * yy)), 0.2);  // the channels are not one signal
}

}  // namespace
}  // namespace rivulet::comp
