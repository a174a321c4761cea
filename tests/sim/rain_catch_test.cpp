// Rain from a direction: the catch law R (u_rel . n_hat) / v_t(D) by hand, and the water the
// simulation's rain puts on flat and vertical panes, in still air and in wind.
#include "rivulet/sim/rain_catch.h"

#include <cmath>

#include <gtest/gtest.h>

#include "rivulet/sim/simulation.h"

namespace rivulet::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;

RainGeometry geometry(double tilt_deg, DropsSide side, std::array<double, 3> air,
                      std::array<double, 3> pane_v = {0, 0, 0}) {
  PaneParams pane;
  pane.tilt_deg = tilt_deg;
  pane.drops_side = side;
  pane.velocity_m_s = pane_v;
  WindParams wind;
  wind.air_m_s = air;
  return rain_geometry(pane, wind);
}

// Gunn-Kinzer through Atlas et al.: v_t(2 mm) = 9.65 - 10.3 e^-1.2 = 6.5477 m/s.
constexpr double kVt2mm = 6.54765;

TEST(RainCatch, DirectionsByHand) {
  const Vec3 d = down_direction(kPi / 2, DropsSide::Far);
  EXPECT_NEAR(d.y, -1.0, 1e-15);
  EXPECT_NEAR(d.z, 0.0, 1e-15);
  EXPECT_NEAR(down_direction(0, DropsSide::Far).z, 1.0, 1e-15);  // looking up at a skylight
  EXPECT_NEAR(down_direction(0, DropsSide::Near).z, -1.0, 1e-15);
  EXPECT_EQ(wet_face_normal(DropsSide::Far).z, -1.0);
}

TEST(RainCatch, FlatVerticalAndWindByHand) {
  for (double v : {2.0, kVt2mm, 9.0}) {
    EXPECT_NEAR(catch_factor(geometry(0, DropsSide::Far, {0, 0, 0}), v), 1.0, 1e-12);
    EXPECT_NEAR(catch_factor(geometry(90, DropsSide::Far, {0, 0, 0}), v), 0.0, 1e-12);
    EXPECT_NEAR(catch_factor(geometry(0, DropsSide::Near, {0, 0, 0}), v), 1.0, 1e-12);
  }
  // 3 m/s from the scene towards the camera drives rain onto the far face: R u / v_t
  EXPECT_NEAR(catch_factor(geometry(90, DropsSide::Far, {0, 0, 3}), kVt2mm), 3 / kVt2mm, 1e-12);
  EXPECT_EQ(catch_factor(geometry(90, DropsSide::Near, {0, 0, 3}), kVt2mm), 0.0);  // lee side
  // a 30 degree windshield (near face) driving at 20 m/s: forward is (0, -cos 30, sin 30)
  const double c30 = std::cos(kPi / 6), s30 = 0.5;
  const RainGeometry car = geometry(30, DropsSide::Near, {0, 0, 0}, {0, -20 * c30, 20 * s30});
  EXPECT_NEAR(catch_factor(car, kVt2mm), c30 + 20 * s30 / kVt2mm, 1e-12);  // 2.39: more than R
  // a side wind along the pane changes nothing
  EXPECT_NEAR(catch_factor(geometry(0, DropsSide::Far, {5, 0, 0}), kVt2mm), 1.0, 1e-12);
}

// The volume-weighted catch over the flux distribution D^3 e^(-Lambda D) v_t(D), done here with
// the trapezoid rule: for a window in a wind u it is u times the flux-weighted mean of 1/v_t.
double window_catch_by_hand(double rate_mm_h, double u) {
  const double lambda = 4.1 * std::pow(rate_mm_h, -0.21);
  double num = 0, den = 0;
  const int n = 5800;
  for (int k = 0; k <= n; ++k) {
    const double d = 0.2 + 5.8 * k / n, wgt = (k == 0 || k == n) ? 0.5 : 1.0;
    const double vt = 9.65 - 10.3 * std::exp(-0.6 * d);
    num += wgt * d * d * d * std::exp(-lambda * d);
    den += wgt * d * d * d * std::exp(-lambda * d) * vt;
  }
  return u * num / den;
}

double emitted_m3(double tilt_deg, std::array<double, 3> air) {
  SimParams p;
  p.pane = {0.3, 0.3, tilt_deg, DropsSide::Far, 0.005};
  p.rain.rate_mm_h = core::Animated(40.0);
  p.rain.splash = false;
  p.wind.air_m_s = air;
  p.surface.bead_fraction = 0;
  p.time.substeps = 2;
  Simulation sim(p);
  sim.advance_to(240);  // 10 s
  return sim.budget().emitted_m3;
}

TEST(RainCatch, TheSimulationCatchesWhatTheLawSays) {
  const double flat_m3 = 40e-3 / 3600 * 0.09 * 10;  // R A t = 10 mL
  EXPECT_NEAR(emitted_m3(0, {0, 0, 0}), flat_m3, 0.03 * flat_m3);
  EXPECT_EQ(emitted_m3(90, {0, 0, 0}), 0.0);
  const double c = window_catch_by_hand(40, 3.0);
  EXPECT_NEAR(c, mean_catch_factor(geometry(90, DropsSide::Far, {0, 0, 3}), 40, 0.2e-3, 6e-3),
              1e-3 * c);
  EXPECT_NEAR(emitted_m3(90, {0, 0, 3}), c * flat_m3, 0.04 * c * flat_m3);
}

}  // namespace
}  // namespace rivulet::sim
