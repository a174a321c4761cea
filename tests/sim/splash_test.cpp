// Splashing (Mundo, Sommerfeld & Tropea 1995): K by hand, satellites only above K = 57.7, the
// volume conserved, and in the simulation the rain's water the same with and without splashes.
#include "rivulet/sim/splash.h"

#include <cmath>

#include <gtest/gtest.h>

#include "rivulet/sim/rain.h"
#include "rivulet/sim/simulation.h"

namespace rivulet::sim {
namespace {

// K = sqrt(We) Re^(1/4), We = rho D u^2 / gamma, Re = rho D u / eta, for a 2 mm drop at 6.5 m/s:
// We = 998.2 * 0.002 * 42.25 / 0.072 = 1171.5, Re = 12977, K = 34.23 * 10.673 = 365.3.
TEST(Splash, MundoKByHand) {
  EXPECT_NEAR(mundo_k(2e-3, 6.5), 365.3, 0.2);
  // the threshold falls near 0.55 mm at terminal speed: v_t(0.55 mm) = 2.20 m/s gives
  // We = 36.9, Re = 1208, K = 6.07 * 5.90 = 35.8 < 57.7; at 0.8 mm, v_t = 3.42 m/s gives K = 72
  EXPECT_LT(mundo_k(0.55e-3, terminal_speed_m_s(0.55)), kMundoSplashK);
  EXPECT_GT(mundo_k(0.8e-3, terminal_speed_m_s(0.8)), kMundoSplashK);
}

TEST(Splash, SatellitesOnlyAboveTheThresholdAndVolumeKept) {
  core::Rng rng({1, 0, 0, 0, core::RngPurpose::Split});
  std::array<SplashPiece, kSplashSatellites + 1> out;
  // the same 1 mm drop: head-on at 1 m/s (K = 17) stays whole, at 6 m/s (K = 158) splashes
  EXPECT_EQ(splash_pieces(1e-3, 1.0, 0, 0, 1e-15, rng, out), 1);
  EXPECT_EQ(out[0].volume_m3, sphere_volume_m3(1e-3));
  ASSERT_EQ(splash_pieces(1e-3, 6.0, 0, 0, 1e-15, rng, out), kSplashSatellites + 1);
  double total = 0;
  const double we = 998.2 * 1e-3 * 36 / 0.072, spread = 0.45 * 1e-3 * std::pow(we, 0.25);
  for (int k = 0; k <= kSplashSatellites; ++k) {
    total += out[k].volume_m3;
    if (k == 0) continue;
    const double r = std::hypot(out[k].dx_m, out[k].dy_m);
    EXPECT_GE(r, spread);
    EXPECT_LE(r, 2 * spread);
    EXPECT_NEAR(out[k].volume_m3, 0.05 * sphere_volume_m3(1e-3), 1e-24);
  }
  EXPECT_NEAR(total, sphere_volume_m3(1e-3), 1e-24);
  // satellites below the smallest drop: no splash
  EXPECT_EQ(splash_pieces(1e-3, 6.0, 0, 0, 1e-9, rng, out), 1);
}

TEST(Splash, AGlancingImpactThrowsItsSatellitesForward) {
  core::Rng rng({2, 0, 0, 0, core::RngPurpose::Split});
  std::array<SplashPiece, kSplashSatellites + 1> out;
  for (int n = 0; n < 50; ++n) {
    ASSERT_EQ(splash_pieces(2e-3, 3.0, 0, -9.0, 1e-15, rng, out), kSplashSatellites + 1);
    // fan half-width pi * 3 / 12 = 45 degrees around -y: every satellite goes down
    for (int k = 1; k <= kSplashSatellites; ++k) EXPECT_LT(out[k].dy_m, 0) << n;
  }
}

TEST(Splash, TheSimulationsWaterIsTheSameWithSplashes) {
  auto run = [](bool splash) {
    SimParams p;
    p.pane = {0.2, 0.2, 0, DropsSide::Far, 0.005};
    p.rain.rate_mm_h = core::Animated(30.0);
    p.rain.splash = splash;
    p.environment.humidity = 1.0;
    Simulation sim(p);
    sim.advance_to(48);
    return sim.budget();
  };
  const WaterBudget with = run(true), without = run(false);
  EXPECT_NEAR(with.emitted_m3, without.emitted_m3, 1e-12 * without.emitted_m3);
  EXPECT_GT(with.emitted_count, without.emitted_count + 100);  // satellites
}

// A flat pane (no running) under heavy rain: satellites thrown past an edge stay with their drop,
// so every drop stays on the glass, and the splash conserves the water.
TEST(Splash, NoSatelliteLandsOffThePane) {
  SimParams p;
  p.pane = {0.02, 0.02, 0, DropsSide::Far, 0.005};
  p.rain.rate_mm_h = core::Animated(200.0);
  p.rain.min_diameter_m = 2e-3;
  p.rain.max_diameter_m = 4e-3;
  p.environment.humidity = 1.0;
  Simulation sim(p);
  for (int f = 0; f < 24; ++f) {
    sim.step_frame();
    for (const Droplet& d : sim.drops()) {
      ASSERT_GE(d.x_m, 0.0) << "frame " << f;
      ASSERT_LE(d.x_m, 0.02) << "frame " << f;
      ASSERT_GE(d.y_m, 0.0) << "frame " << f;
      ASSERT_LE(d.y_m, 0.02) << "frame " << f;
    }
  }
  EXPECT_GT(sim.budget().emitted_count, 0u);
}

}  // namespace
}  // namespace rivulet::sim
