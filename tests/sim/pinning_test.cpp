// Pinning: Furmidge retention by hand; a resting drop starts just above the static critical
// volume and not just below it.
#include "rivulet/sim/pinning.h"

#include <cmath>
#include <vector>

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

bool slides(double volume_m3, double tilt_deg = 90) {
  SimParams p = still_pane();
  p.pane.tilt_deg = tilt_deg;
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

// The model's contact width w(V) = 2a, worked out here from its stated shape (puddle.h): a cap
// at the mean angle whose height h_cap saturates as h = h_cap / (1 + (h_cap/h_p)^4)^(1/4),
// h_p = 2 l_c sin(theta/2) / sqrt(cos tilt), with V = pi h (3a^2 + h^2) / 6.
double model_width_m(double volume_m3, double tilt_rad) {
  const double theta = 30 * kPi / 180, t = std::tan(theta / 2);
  const double a_cap = std::cbrt(6 * volume_m3 / (kPi * t * (3 + t * t)));
  const double h_cap = a_cap * t;
  const double l_c = std::sqrt(0.072 / (998.2 * 9.80665));
  const double h_p = 2 * l_c * std::sin(theta / 2) / std::sqrt(std::cos(tilt_rad));
  const double h = h_cap / std::pow(1 + std::pow(h_cap / h_p, 4), 0.25);
  return 2 * std::sqrt((6 * volume_m3 / (kPi * h) - h * h) / 3);
}

// Furmidge's balance rho V g sin(alpha) = k gamma w(V) (cos theta_r - cos theta_a), solved for V.
double furmidge_volume_m3(double tilt_rad) {
  const double retention = kPi / 4 * 0.072 * (std::cos(kPi / 12) - std::cos(kPi / 4));
  double lo = 1e-10, hi = 1e-5;
  for (int k = 0; k < 200; ++k) {
    const double v = std::sqrt(lo * hi);
    (998.2 * v * 9.80665 * std::sin(tilt_rad) > retention * model_width_m(v, tilt_rad) ? hi : lo) =
        v;
  }
  return lo;
}

TEST(Pinning, CriticalVolumeAgainstTiltFollowsFurmidge) {
  std::vector<double> found;
  for (double tilt_deg : {30.0, 45.0, 60.0, 90.0}) {
    double lo = 1e-9, hi = 2e-7;  // bisect on what the simulation does
    for (int k = 0; k < 30; ++k) {
      const double v = std::sqrt(lo * hi);
      (slides(v, tilt_deg) ? hi : lo) = v;
    }
    const double expected = furmidge_volume_m3(tilt_deg * kPi / 180);
    EXPECT_NEAR(hi, expected, 0.15 * expected) << tilt_deg;
    found.push_back(hi);
  }
  // Similar caps would give V ~ (sin alpha)^(-3/2): 2.83 between 30 and 90 degrees; the
  // flattening of the larger drops at 30 degrees makes it steeper, towards (sin alpha)^-2 = 4.
  const double ratio = found[0] / found[3];
  EXPECT_GT(ratio, 2.83);
  EXPECT_LT(ratio, 4.0);
}

}  // namespace
}  // namespace rivulet::sim
