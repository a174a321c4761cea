// Mip pyramid: exact texels at pixel centres, bilinear midpoints, box averages, black outside.
#include "rivulet/comp/image/mip_pyramid.h"

#include <gtest/gtest.h>

#include "comp/comp_fixtures.h"

namespace rivulet::comp {
namespace {

io::Plate ramp(const io::PixelBox& data) {
  return testing::coordinate_plate({0, 0, 63, 63}, data, 1.0f);
}

TEST(MipPyramid, PixelCentresAreExact) {
  const io::Plate img = ramp({3, 5, 40, 30});
  const MipPyramid mip(img);
  const Rgba c = mip.bilinear(10.5, 20.5);
  EXPECT_FLOAT_EQ(c[0], 10.0f);
  EXPECT_FLOAT_EQ(c[1], 20.0f);
  const Rgba m = mip.bilinear(11.0, 20.5);  // halfway between columns 10 and 11
  EXPECT_FLOAT_EQ(m[0], 10.5f);
}

TEST(MipPyramid, OutsideDataWindowIsBlack) {
  const io::Plate img = ramp({3, 5, 40, 30});
  const MipPyramid mip(img);
  const Rgba c = mip.bilinear(2.5, 10.5);
  EXPECT_EQ(c[3], 0.0f);
  const Rgba edge = mip.bilinear(3.0, 10.5);  // half on column 2 (black), half on column 3
  EXPECT_FLOAT_EQ(edge[3], 0.5f);
}

TEST(MipPyramid, LevelOneAveragesTwoByTwo) {
  const io::Plate img = ramp({0, 0, 31, 31});
  const MipPyramid mip(img);
  // Level-1 texel (2, 3) covers level-0 columns 4-5 and rows 6-7: mean x 4.5, mean y 6.5; its
  // centre is at level-0 coordinate (5, 7).
  const Rgba c = mip.filtered(5.0, 7.0, 2.0);
  EXPECT_FLOAT_EQ(c[0], 4.5f);
  EXPECT_FLOAT_EQ(c[1], 6.5f);
  EXPECT_GE(mip.levels(), 5);
}

TEST(MipPyramid, OddOriginKeepsBlocksAligned) {
  const io::Plate img = ramp({3, 3, 20, 20});
  const MipPyramid mip(img);
  // Level-1 texel over columns 2-3, rows 2-3: only (3, 3) has data, so the mean alpha is 1/4.
  const Rgba c = mip.filtered(3.0, 3.0, 2.0);
  EXPECT_FLOAT_EQ(c[3], 0.25f);
  EXPECT_FLOAT_EQ(c[0], 0.75f);
}

}  // namespace
}  // namespace rivulet::comp
