// Lat-long lookups: straight up is the top row, straight ahead the centre column, straight behind
// the camera the left/right seam, bilinear between texel centres; a uniform map is its colour.
#include "rivulet/comp/environment_map.h"

#include <gtest/gtest.h>

#include "comp/comp_fixtures.h"

namespace rivulet::comp {
namespace {

// 4 x 2 lat-long: red = column index, green = row index, blue 0.5.
io::Plate tiny_env() {
  return testing::coordinate_plate({0, 0, 3, 1}, {0, 0, 3, 1}, 0.5f);
}

TEST(EnvironmentMap, UniformIsItsColour) {
  const EnvironmentMap m({0.1f, 0.2f, 0.3f});
  EXPECT_TRUE(m.uniform());
  EXPECT_FLOAT_EQ(m.lookup(Vec3(0.3, -0.2, 0.9))[1], 0.2f);
}

TEST(EnvironmentMap, LatLongDirections) {
  const EnvironmentMap m(tiny_env());
  // Straight ahead (-z): u = 0.5, between columns 1 and 2; the horizon v = 0.5, between rows.
  auto a = m.lookup(Vec3(0, 0, -1));
  EXPECT_FLOAT_EQ(a[0], 1.5f);
  EXPECT_FLOAT_EQ(a[1], 0.5f);
  // Straight up: v = 0, clamped to the top row.
  EXPECT_FLOAT_EQ(m.lookup(Vec3(0, 1, 0))[1], 0.0f);
  EXPECT_FLOAT_EQ(m.lookup(Vec3(0, -1, 0))[1], 1.0f);
  // Right (+x): u = 0.75 -> column 2.5 - 0.5 = between 2 and 3.
  EXPECT_FLOAT_EQ(m.lookup(Vec3(1, 0, 0))[0], 2.5f);
  // Behind the camera (+z): u = 1, the seam: halfway between column 3 and column 0 (wrapped).
  EXPECT_FLOAT_EQ(m.lookup(Vec3(0, 0, 1))[0], 1.5f);
  EXPECT_FLOAT_EQ(m.lookup(Vec3(0, 0, 1))[2], 0.5f);
}

}  // namespace
}  // namespace rivulet::comp
