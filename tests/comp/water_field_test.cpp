// The water field's bilinear lookup, worked by hand on a 2x2 field of a 2 m x 2 m pane: texel
// centres are at x = 0.5, 1.5 and y = 1.5 (row 0, the top), 0.5; the pane's centre (1, 1) weighs
// the four texels 1/4 each; water-free texels thin the coverage but not the thickness or the
// normal of the wet ones; outside the pane the glass is dry.
#include "rivulet/comp/water_field.h"

#include <cmath>

#include <gtest/gtest.h>

namespace rivulet::comp {
namespace {

WaterField two_by_two() {
  WaterField f(2, 2, 2.0, 2.0);
  WaterTexel wet;
  wet.coverage = 1;
  wet.thickness_m = 2e-3f;
  wet.nx = 0.6f;
  wet.nz = 0.8f;
  wet.wetness = 1;
  wet.trail = 0.5f;
  f.set(0, 0, wet);  // top-left
  WaterTexel film;
  film.wetness = 0.2f;
  f.set(1, 1, film);  // bottom-right: film only
  return f;
}

TEST(WaterField, TexelCentreGivesTheTexel) {
  const WaterField f = two_by_two();
  const WaterTexel t = f.sample(0.5, 1.5);
  EXPECT_FLOAT_EQ(t.coverage, 1.0f);
  EXPECT_FLOAT_EQ(t.thickness_m, 2e-3f);
  EXPECT_FLOAT_EQ(t.nx, 0.6f);
  EXPECT_FLOAT_EQ(t.nz, 0.8f);
  EXPECT_FLOAT_EQ(t.trail, 0.5f);
}

TEST(WaterField, CentreWeighsFourTexelsAndDryOnesDoNotThinTheDrop) {
  const WaterField f = two_by_two();
  const WaterTexel t = f.sample(1.0, 1.0);
  EXPECT_FLOAT_EQ(t.coverage, 0.25f);
  EXPECT_FLOAT_EQ(t.wetness, (1.0f + 0.2f) / 4);
  EXPECT_FLOAT_EQ(t.thickness_m, 2e-3f);  // only the wet texel has thickness
  EXPECT_FLOAT_EQ(t.nx, 0.6f);
  EXPECT_FLOAT_EQ(t.nz, 0.8f);
  EXPECT_FLOAT_EQ(t.trail, 0.5f);
}

TEST(WaterField, NormalsOfTwoDropsAreAveragedAndRenormalised) {
  WaterField f(2, 1, 2.0, 1.0);
  WaterTexel a;
  a.coverage = 1;
  a.nx = 0.6f;
  a.nz = 0.8f;
  WaterTexel b = a;
  b.nx = -0.6f;
  f.set(0, 0, a);
  f.set(1, 0, b);
  const WaterTexel t = f.sample(1.0, 0.5);  // halfway: (0, 0, 0.8) renormalised
  EXPECT_NEAR(t.nx, 0.0f, 1e-7);
  EXPECT_FLOAT_EQ(t.nz, 1.0f);
}

TEST(WaterField, OutsideThePaneIsDryAndWetMeansWaterOrFilm) {
  const WaterField f = two_by_two();
  const WaterTexel t = f.sample(-3.0, 5.0);
  EXPECT_EQ(t.coverage, 0.0f);
  EXPECT_EQ(t.nz, 1.0f);
  EXPECT_TRUE(f.wet(0, 0));
  EXPECT_FALSE(f.wet(1, 0));
  EXPECT_TRUE(f.wet(1, 1));  // film alone
}

}  // namespace
}  // namespace rivulet::comp
