// Detachment of hanging drops on a pane facing down (thesis 2.5.3).
#include "rivulet/sim/detachment.h"

#include <cmath>

#include <gtest/gtest.h>

#include "rivulet/sim/cap.h"
#include "rivulet/sim/simulation.h"

namespace rivulet::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;

TEST(Detachment, ForcesByHand) {
  EXPECT_NEAR(adhesion_force_N(1e-3, kPi / 2), 2 * kPi * 1e-3 * 0.072, 1e-15);
  EXPECT_NEAR(pull_off_force_N(1e-5, kPi), 1e-5 * 9.80665, 1e-18);
  EXPECT_EQ(pull_off_force_N(1e-5, kPi / 3), 0.0);  // facing up: the pane carries it
}

// Volume where m g = 2 pi a gamma sin(theta) on a ceiling (tilt 180), theta the cap angle.
double detach_volume(double theta) {
  double lo = 1e-12, hi = 1e-3;
  for (int k = 0; k < 200; ++k) {
    const double v = std::sqrt(lo * hi);
    const Cap c = cap_from_volume(v, theta);
    (998.2 * v * 9.80665 > 2 * kPi * c.base_radius_m * 0.072 * std::sin(theta) ? hi : lo) = v;
  }
  return lo;
}

TEST(Detachment, OnACeilingBigDropsFallSmallOnesHang) {
  const double theta = 0.5 * (105 + 80) * kPi / 180;
  const double vc = detach_volume(theta);
  EXPECT_TRUE(
      detaches(998.2 * vc * 1.05, kPi, cap_from_volume(vc * 1.05, theta).base_radius_m, theta));
  EXPECT_FALSE(
      detaches(998.2 * vc * 0.95, kPi, cap_from_volume(vc * 0.95, theta).base_radius_m, theta));
  for (double tilt_deg : {120.0, 180.0}) {
    SimParams p;
    p.pane = {0.1, 0.1, tilt_deg, DropsSide::Far, 0.005};
    p.surface.advancing_deg = 105;
    p.surface.receding_deg = 80;
    p.surface.heterogeneity = 0;
    p.surface.max_radius_m = 1.0;  // no splitting, beads or trails
    p.surface.bead_fraction = 0;
    p.surface.film_m = 0;
    p.surface.trail_min_m3 = 0;
    p.environment.humidity = 1.0;
    const double cosine = -std::cos(tilt_deg * kPi / 180);
    // at tilt 120 only half the weight pulls: the drop must be 2^(3/2) larger to fall
    const double v_fall = vc * std::pow(1.0 / cosine, 1.5);
    p.drops = {{0.03, 0.05, v_fall * 0.9, 0, 0}, {0.07, 0.05, v_fall * 1.1, 0, 0}};
    Simulation sim(p);
    sim.step_frame();
    ASSERT_EQ(sim.drops().size(), 1u) << tilt_deg;
    EXPECT_EQ(sim.drops()[0].id, 1u);
    EXPECT_NEAR(sim.budget().removed_m3, v_fall * 1.1, 1e-15);
  }
}

// The case: 45/15 glass under a horizontal pane. A hanging drop keeps its cap (the
// weight pulls it off the glass, it does not flatten it) at the mean angle 30 deg; it falls at
// rho V g = 2 pi a gamma sin(30 deg), which with a = cbrt(cap_k V) is V = 168 uL. Fed by
// condensation, the pendant drop grows without splitting until it drips at that size, and the
// drip is booked as removed.
TEST(Detachment, APendantDropGrowsUntilItDripsAtTheCriterion) {
  const double theta = 30 * kPi / 180;
  const double vc = detach_volume(theta);
  EXPECT_NEAR(vc, 168e-9, 2e-9);
  SimParams p;
  p.pane = {0.1, 0.1, 180, DropsSide::Far, 0.005};
  p.surface.heterogeneity = 0;
  p.surface.film_m = 0;
  p.environment.humidity = 1.0;
  p.time.substeps = 2;
  p.rain.condensation_mm_h = 7.2;  // 2e-6 m/s on 0.01 m^2: 0.42 uL a substep to one drop
  p.rain.condensation_nucleation = 0;
  p.drops = {{0.05, 0.05, 160e-9, 0, 0}};
  Simulation sim(p);
  double last_m3 = 0;
  for (int f = 0; f < 24 && sim.budget().removed_m3 == 0; ++f) {
    if (!sim.drops().empty()) last_m3 = sim.drops()[0].volume_m3;
    ASSERT_LE(sim.drops().size(), 1u);  // never split
    sim.step_frame();
  }
  EXPECT_GT(sim.budget().removed_m3, 0.0);
  EXPECT_NEAR(sim.budget().removed_m3, vc, 0.5e-9);  // within one substep of growth
  EXPECT_LE(last_m3, vc);
}

TEST(Detachment, NeverOnAPaneFacingUp) {
  SimParams p;
  p.pane = {0.1, 0.1, 60, DropsSide::Far, 0.005};
  p.environment.humidity = 1.0;
  p.surface.max_radius_m = 1.0;
  p.drops = {{0.05, 0.05, 200e-9, 0, 0}};
  Simulation sim(p);
  sim.step_frame();
  EXPECT_EQ(sim.budget().removed_m3, 0.0);
}

}  // namespace
}  // namespace rivulet::sim
