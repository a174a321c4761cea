// Breath figures (Beysens & Knobler 1986; Beysens 1995): the shares by hand, R ~ t^(1/3) for
// isolated drops, and in the coalescence regime a mean radius ~ t with the coverage near 55 %
// at 90 degrees.
#include "rivulet/sim/breath_figure.h"

#include <cmath>

#include <gtest/gtest.h>

#include "rivulet/sim/simulation.h"

namespace rivulet::sim {
namespace {

TEST(BreathFigure, SharesByHand) {
  const CondensationSplit s = condensation_split(1e-6, 0.5, 0.1, 4, 0.2);
  EXPECT_NEAR(s.nuclei_m3, 0.2 * 5e-8, 1e-22);
  EXPECT_NEAR(s.per_drop_m3, 0.8 * 5e-8 / 4, 1e-22);
  EXPECT_NEAR(condensation_split(1e-6, 0.5, 0.1, 0, 0.2).nuclei_m3, 5e-8, 1e-22);
  const CondensationSplit f = condensation_split(1e-6, 0.5, 0.1, 4, 0.2, 0.5);
  EXPECT_NEAR(f.fog_m3, 2.5e-8, 1e-22);
  EXPECT_NEAR(f.nuclei_m3, 1e-8, 1e-22);
  EXPECT_NEAR(f.per_drop_m3, 0.3 * 5e-8 / 4, 1e-22);
}

SimParams fog(double q_mm_h, double nucleation) {
  SimParams p;
  p.pane = {0.1, 0.1, 0, DropsSide::Near, 0.005};
  p.surface.advancing_deg = 90;
  p.surface.receding_deg = 90;
  p.surface.heterogeneity = 0;
  p.surface.film_m = 0;
  p.environment.humidity = 1.0;
  p.rain.condensation_mm_h = q_mm_h;
  p.rain.condensation_nucleation = nucleation;
  p.time.substeps = 1;
  return p;
}

double mean_radius(const Simulation& sim) {
  double s = 0;
  for (const Droplet& d : sim.drops()) s += sim.base_radius_m(d);
  return s / static_cast<double>(sim.drops().size());
}

// Slope of log R over log t between two times.
double exponent(double r1, double t1, double r2, double t2) {
  return std::log(r2 / r1) / std::log(t2 / t1);
}

TEST(BreathFigure, IsolatedDropsGrowAsTheCubeRootOfTime) {
  SimParams p = fog(0.2, 0.0);  // drops stay far below the capillary length (no puddles)
  p.retire.min_volume_m3 = 1e-18;
  p.drops = {{0.01, 0.01, 1e-16, 0, 0}, {0.04, 0.04, 1e-16, 0, 0}};
  Simulation sim(p);
  sim.advance_to(24);
  const double r1 = mean_radius(sim);
  sim.advance_to(192);
  const double r2 = mean_radius(sim);
  ASSERT_EQ(sim.drops().size(), 2u);
  EXPECT_NEAR(exponent(r1, 1.0, r2, 8.0), 1.0 / 3, 0.01);
}

TEST(BreathFigure, CoalescenceRegimeGrowsLinearlyAndCoversAbout55Percent) {
  SimParams p = fog(60.0, 0.0);
  p.rain.condensation_volume_m3 = 0.002e-9;
  p.retire.min_volume_m3 = 1e-6 * 1e-9;
  p.rain.start = StartState::Scatter;  // dense nucleation
  p.rain.start_count = 12000;
  p.rain.start_volume_min_m3 = p.rain.start_volume_max_m3 = 0.002e-9;
  Simulation sim(p);
  // 20 s and 40 s: drops of 1-2 mm, still well below the capillary length (puddles), and
  // hundreds of them on the pane
  sim.advance_to(480);
  const double r1 = mean_radius(sim), c1 = sim.stats().coverage;
  sim.advance_to(960);
  const double r2 = mean_radius(sim), c2 = sim.stats().coverage;
  std::printf("drops %zu, coverage %.3f -> %.3f, radius %.3g -> %.3g m, exponent %.3f\n",
              sim.drops().size(), c1, c2, r1, r2, exponent(r1, 20, r2, 40));
  EXPECT_NEAR(c2, 0.55, 0.05);
  EXPECT_NEAR(c1, c2, 0.08);  // levelling off (it was 0.39 at 10 s)
  EXPECT_NEAR(exponent(r1, 20.0, r2, 40.0), 1.0, 0.2);
}

}  // namespace
}  // namespace rivulet::sim
