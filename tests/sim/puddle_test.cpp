// Puddles: height saturating at 2 l_c sin(theta/2) (de Gennes, Brochard-Wyart & Quere 2004),
// the cap for small drops, continuous in between; and on a flat pane in the simulation.
#include "rivulet/sim/puddle.h"

#include <cmath>

#include <gtest/gtest.h>

#include "rivulet/sim/cap.h"
#include "rivulet/sim/simulation.h"

namespace rivulet::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kTheta = 30 * kPi / 180;  // the mean angle of 45/15 glass

DropShape shape(double volume_m3, double tilt_rad = 0) {
  const double t = std::tan(kTheta / 2);
  return drop_shape(volume_m3, kTheta, 6.0 / (kPi * t * (3 + t * t)), t,
                    puddle_height_m(kTheta, tilt_rad));
}

TEST(Puddle, HeightByHand) {
  // l_c = sqrt(0.072 / (998.2 * 9.80665)) = 2.7121 mm; 2 l_c sin(15 deg) = 1.4039 mm
  EXPECT_NEAR(puddle_height_m(kTheta, 0), 2 * 2.7121e-3 * 0.258819, 1e-7);
  // on a 60 degree slope only half the weight presses: l_c grows by sqrt(2)
  EXPECT_NEAR(puddle_height_m(kTheta, kPi / 3), std::sqrt(2.0) * 1.40387e-3, 1e-7);
  EXPECT_EQ(puddle_height_m(kTheta, kPi / 2), 0.0);  // a window: no puddles
  EXPECT_EQ(puddle_height_m(kTheta, kPi), 0.0);      // a ceiling: drops hang
}

TEST(Puddle, SmallDropsAreCapsLargeOnesSaturate) {
  // h_cap / h_p = 0.05, 0.12, 0.25: the shape is the cap to 3e-6, 1e-4, 2e-3
  for (const auto& [v_ul, tolerance] : {std::pair{0.01, 3e-6}, {0.1, 1e-4}, {1.0, 2e-3}}) {
    const Cap cap = cap_from_volume(v_ul * 1e-9, kTheta);
    const DropShape s = shape(v_ul * 1e-9);
    EXPECT_NEAR(s.height_m, cap.height_m, tolerance * cap.height_m) << v_ul;
    EXPECT_NEAR(s.base_radius_m, cap.base_radius_m, tolerance * cap.base_radius_m) << v_ul;
  }
  const double h_p = 1.40387e-3;
  for (double v_ml : {2.0, 10.0}) {
    const DropShape s = shape(v_ml * 1e-6);
    EXPECT_NEAR(s.height_m, h_p, 0.01 * h_p) << v_ml;
    // the shape is a cap of that height and base: V = pi h (3 a^2 + h^2) / 6 holds
    EXPECT_NEAR(cap_volume_m3(s.base_radius_m, s.apparent_angle_rad), v_ml * 1e-6,
                1e-9 * v_ml * 1e-6);
  }
  // a window never flattens its drops
  EXPECT_NEAR(shape(2e-6, kPi / 2).height_m, cap_from_volume(2e-6, kTheta).height_m, 1e-12);
}

TEST(Puddle, HeightGrowsContinuouslyAndNeverPassesThePuddleHeight) {
  double previous = 0;
  for (double v = 1e-12; v < 1e-4; v *= 1.01) {
    const double h = shape(v).height_m;
    ASSERT_GT(h, previous) << v;
    if (previous > 0) {
      ASSERT_LT(h / previous, 1.0034) << v;  // at most (1.01)^(1/3): no jumps
    }
    ASSERT_LE(h, 1.40387e-3 * (1 + 1e-9)) << v;
    previous = h;
  }
}

// A big drop on a flat pane spreads into a puddle of the saturated height, as the AOVs draw it
// (a cap through the drop's contact_angle_rad).
TEST(Puddle, AFlatPaneMakesPuddles) {
  SimParams p;
  p.pane = {0.3, 0.3, 0, DropsSide::Far, 0.005};
  p.surface.heterogeneity = 0;
  p.environment.humidity = 1.0;
  p.drops = {{0.15, 0.15, 3e-6, 0, 0}};
  Simulation sim(p);
  sim.step_frame();
  ASSERT_EQ(sim.drops().size(), 1u);
  const Droplet& d = sim.drops()[0];
  const Cap drawn = cap_from_volume(d.volume_m3, d.contact_angle_rad);
  EXPECT_NEAR(drawn.height_m, 1.40387e-3, 0.01 * 1.40387e-3);
  EXPECT_NEAR(drawn.base_radius_m, sim.base_radius_m(d), 1e-9);
  EXPECT_NEAR(sim.puddle_height_m(kTheta), 1.40387e-3, 1e-7);
}

}  // namespace
}  // namespace rivulet::sim
