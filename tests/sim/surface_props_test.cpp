// Affinity (thesis 16.3.1, Algorithm 5) and the contact angles it gives.
#include "rivulet/sim/surface_props.h"

#include <cmath>

#include <gtest/gtest.h>

namespace rivulet::sim {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180;

TEST(SurfaceProps, ThesisExamplesOfAffinity) {
  // aff 5, R = 15 -> 1/3; R = 45 -> 1/9; R never below 1
  EXPECT_NEAR(5.0 / affinity_code(15.0 / 255), 1.0 / 3, 1e-12);
  EXPECT_NEAR(5.0 / affinity_code(45.0 / 255), 1.0 / 9, 1e-12);
  EXPECT_EQ(affinity_code(0.0), 1.0);
}

TEST(SurfaceProps, NeutralAffinityGivesTheMaterialAngles) {
  SurfaceParams s;
  s.advancing_deg = 50;
  s.receding_deg = 20;
  const SurfaceProps p = surface_props(s, kReferenceAffinity);
  EXPECT_DOUBLE_EQ(p.factor, 1.0);
  EXPECT_NEAR(p.advancing_rad, 50 * kDeg, 1e-12);
  EXPECT_NEAR(p.receding_rad, 20 * kDeg, 1e-12);
  EXPECT_NEAR(p.mean_rad, 35 * kDeg, 1e-12);
  EXPECT_NEAR(p.cos_difference, std::cos(20 * kDeg) - std::cos(50 * kDeg), 1e-12);
}

TEST(SurfaceProps, DarkerIsStickier) {
  SurfaceParams s;
  const SurfaceProps dark = surface_props(s, s.aff / 100), light = surface_props(s, s.aff / 220);
  EXPECT_GT(dark.cos_difference, light.cos_difference);  // more hysteresis, more retention
  // hysteresis scales with sqrt(f): f = 128/100 -> 30 deg * 1.1314 = 33.94 deg
  EXPECT_NEAR(dark.receding_rad, (45 - 30 * std::sqrt(1.28)) * kDeg, 1e-9);
  EXPECT_NEAR(surface_props(s, s.aff / 10).receding_rad, 0.5 * kDeg, 1e-12);  // clamped
}

TEST(SurfaceProps, FieldSamplesTheMapRowZeroAtTheTop) {
  SimParams p;
  p.pane = {1.0, 1.0, 90, DropsSide::Far, 0.005};
  p.surface.heterogeneity = 0;
  Map2D map;
  map.width = 1;
  map.height = 2;
  map.values = {10.0f / 255, 200.0f / 255};  // top dark, bottom light
  const SurfaceGrid grid(2, 2, 1.0, 1.0);
  const SurfaceField field(p, map, grid);
  EXPECT_NEAR(field.at(0.5, 0.9).affinity, 5.0 / 10, 1e-6);
  EXPECT_NEAR(field.at(0.5, 0.1).affinity, 5.0 / 200, 1e-6);
}

}  // namespace
}  // namespace rivulet::sim
