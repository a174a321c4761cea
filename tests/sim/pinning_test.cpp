// Pinning: Furmidge retention by hand; a resting drop starts just above the static critical
// volume and not just below it.
#include "rivulet/sim/pinning.h"

#include <cmath>

#include <gtest/gtest.h>

#include "rivulet/sim/simulation.h"

namespace rivulet::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;

TEST(Pinning, FurmidgeByHand) {
  // k = pi/4, w = 4 mm, gamma = 0.072, cos 15 - cos 45 = 0.258819...
  const double expected = kPi / 4 * 4e-3 * 0.072 * (std::cos(kPi / 12) - std::cos(kPi / 4));
  EXPECT_NEAR(furmidge_retention_N(4e-3, kPi / 12, kPi / 4), expected, 1e-15);
  EXPECT_NEAR(expected, 5.8546e-5, 1e-8);
  EXPECT_TRUE(starts_sliding(expected * 1.001, expected));
  EXPECT_FALSE(starts_sliding(expected * 0.999, expected));
}

// The static critical volume on a vertical pane, worked out from the formulas alone:
// rho V g = k (2a) gamma (cos r - cos a) with a^3 = 6 V / (pi t (3 + t^2)), t = tan(mean/2).
double critical_volume_m3(double adv_deg, double rec_deg) {
  const double adv = adv_deg * kPi / 180, rec = rec_deg * kPi / 180;
  const double t = std::tan(0.25 * (adv + rec));
  const double c = 6.0 / (kPi * t * (3 + t * t));
  const double k = kPi / 4 * 2 * 0.072 * (std::cos(rec) - std::cos(adv)) * std::cbrt(c);
  // rho g V = k V^(1/3)  ->  V = (k / (rho g))^(3/2)
  return std::pow(k / (998.2 * 9.80665), 1.5);
}

SimParams still_pane() {
  SimParams p;
  p.pane = {0.2, 0.2, 90.0, DropsSide::Far, 0.005};
  p.surface.heterogeneity = 0;
  p.surface.film_m = 0;  // no trail, no beads: the drop keeps its volume
  p.surface.trail_min_m3 = 0;
  p.surface.bead_fraction = 0;
  p.environment.humidity = 1.0;  // no evaporation
  p.time.substeps = 4;
  return p;
}

bool slides(double volume_m3) {
  SimParams p = still_pane();
  p.drops.push_back({0.1, 0.15, volume_m3, 0, 0});
  Simulation sim(p);
  sim.step_frame();
  return sim.drops().at(0).moving;
}

TEST(Pinning, StartsJustAboveStaticCriticalVolume) {
  const double vc = critical_volume_m3(45, 15);
  EXPECT_GT(vc, 5e-9);  // about 10 uL on 45/15 glass
  EXPECT_LT(vc, 30e-9);
  EXPECT_TRUE(slides(vc * 1.01));
  EXPECT_FALSE(slides(vc * 0.99));
}

TEST(Pinning, MovingDropStopsBelowTheDynamicThreshold) {
  // A drop launched at 5 cm/s but below the dynamic threshold (0.8 of static) decelerates to rest;
  // one between the dynamic and static thresholds keeps sliding once moving.
  const double vc = critical_volume_m3(45, 15);
  const double vd = vc * std::pow(0.8, 1.5);  // rho g V = 0.8 k V^(1/3)
  for (const auto& [volume, keeps] : {std::pair{vd * 0.95, false}, std::pair{vd * 1.1, true}}) {
    SimParams p = still_pane();
    p.drops.push_back({0.1, 0.15, volume, 0, -0.05});
    Simulation sim(p);
    for (int f = 0; f < 12; ++f) sim.step_frame();
    EXPECT_EQ(sim.drops().at(0).moving, keeps) << volume;
  }
}

}  // namespace
}  // namespace rivulet::sim
