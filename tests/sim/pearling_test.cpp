// Pearling of running drops (Podgorski, Flesselles & Limat 2001): the law by hand, and in the
// simulation a drop pearls above the onset speed and not below it.
#include "rivulet/sim/pearling.h"

#include <cmath>

#include <gtest/gtest.h>

#include "rivulet/sim/simulation.h"
#include "sim/sliding_drop.h"

namespace rivulet::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180;

TEST(Pearling, OnsetByHand) {
  const double r = 15 * kDeg;  // 0.261799 rad
  EXPECT_NEAR(corner_capillary_number(r), 0.0179435 / 90, 1e-8);
  EXPECT_NEAR(pearling_capillary_number(r), 2 * 0.0179435 / 90, 1e-8);
  EXPECT_NEAR(pearling_speed_m_s(r), 72.0 * 2 * 0.0179435 / 90, 1e-5);  // 28.7 mm/s
  const double ca_c = corner_capillary_number(r);
  EXPECT_DOUBLE_EQ(corner_half_angle_rad(0.5 * ca_c, ca_c), kPi / 2);  // round
  EXPECT_NEAR(corner_half_angle_rad(1.5 * ca_c, ca_c), std::asin(2.0 / 3), 1e-12);
  EXPECT_NEAR(corner_half_angle_rad(2 * ca_c, ca_c), 30 * kDeg, 1e-12);  // Podgorski's 60 deg
}

std::size_t pearls_at(double speed_ratio) {
  const double u_p = 72.0 * 2 * std::pow(15 * kDeg, 3) / 90;
  const double u = speed_ratio * u_p;
  SimParams p;
  p.pane = {0.1, 0.4, 90, DropsSide::Far, 0.005};
  p.surface.heterogeneity = 0;
  p.surface.film_m = 0;  // no trail: the drop keeps its volume and its speed
  p.surface.trail_min_m3 = 0;
  p.environment.humidity = 1.0;
  p.drops = {{0.05, 0.38, testing::window_volume_for_speed(u), 0, -u}};
  Simulation sim(p);
  sim.advance_to(12);  // 0.5 s, about 14 mm of travel
  EXPECT_TRUE(sim.drops()[0].moving);
  if (sim.drops().size() == 1) {
    EXPECT_NEAR(-sim.drops()[0].vy_m_s, u, 0.02 * u) << speed_ratio;  // ran at that speed
  }
  return sim.drops().size() - 1;
}

// Within the stated tolerance: no pearls at 0.9 U_p, a pearl at 1.1 U_p (one: the 3 % it
// sheds slows this drop, just above its sliding threshold, below the onset again).
TEST(Pearling, OnsetInTheSimulationWithinTenPercent) {
  EXPECT_EQ(pearls_at(0.9), 0u);
  EXPECT_GE(pearls_at(1.1), 1u);
}

}  // namespace
}  // namespace rivulet::sim
