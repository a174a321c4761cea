// Tests of emission (DESIGN.md "Simulation model" step 1): scripted drops as given and booked,
// the thesis's row start state (16.3) at hand-computed places, the scatter inside the pane and
// in the volume range, condensation and rain volumes against rate x area x time.
#include <cmath>

#include <gtest/gtest.h>

#include "rivulet/sim/simulation.h"

namespace rivulet::sim {
namespace {

// A level, saturated pane: nothing slides or evaporates, so what is emitted stays put.
SimParams still_pane(double width_m, double height_m) {
  SimParams p;
  p.pane = {width_m, height_m, 0, DropsSide::Far, 0.005};
  p.environment.humidity = 1.0;
  p.rain.rate_mm_h = core::Animated(0.0);
  return p;
}

TEST(Emission, ScriptedDropsAreAddedAsGivenAndBooked) {
  SimParams p = still_pane(0.2, 0.1);
  p.drops = {{0.05, 0.04, 12e-9, 0, 0}, {0.15, 0.06, 3e-9, 0.01, 0}};
  const Simulation sim(p);
  ASSERT_EQ(sim.drops().size(), 2u);
  EXPECT_EQ(sim.drops()[0].x_m, 0.05);
  EXPECT_EQ(sim.drops()[0].y_m, 0.04);
  EXPECT_EQ(sim.drops()[0].volume_m3, 12e-9);
  EXPECT_FALSE(sim.drops()[0].moving);
  EXPECT_TRUE(sim.drops()[1].moving);  // given a velocity
  EXPECT_NE(sim.drops()[0].id, sim.drops()[1].id);
  EXPECT_EQ(sim.budget().emitted_count, 2u);
  EXPECT_DOUBLE_EQ(sim.budget().emitted_m3, 15e-9);
}

TEST(Emission, ARowStartsEvenlyAcrossTheTop) {
  SimParams p = still_pane(0.4, 0.3);
  p.rain.start = StartState::Row;
  p.rain.start_count = 4;
  p.rain.start_volume_min_m3 = p.rain.start_volume_max_m3 = 5e-9;
  const Simulation sim(p);
  ASSERT_EQ(sim.drops().size(), 4u);
  // spacing = 0.4 / 4 = 0.1 m: centres at 0.05, 0.15, 0.25, 0.35; y = 0.3 - 0.5 min(0.1, 0.006).
  for (int k = 0; k < 4; ++k) {
    EXPECT_NEAR(sim.drops()[k].x_m, 0.05 + 0.1 * k, 1e-12);
    EXPECT_NEAR(sim.drops()[k].y_m, 0.297, 1e-12);
    EXPECT_DOUBLE_EQ(sim.drops()[k].volume_m3, 5e-9);
  }
}

TEST(Emission, AScatterStaysOnThePaneAndInTheVolumeRange) {
  SimParams p = still_pane(0.3, 0.2);
  p.rain.start = StartState::Scatter;
  p.rain.start_count = 200;
  p.rain.start_volume_min_m3 = 2e-9;
  p.rain.start_volume_max_m3 = 8e-9;
  const Simulation sim(p);
  ASSERT_EQ(sim.drops().size(), 200u);
  double mean_x = 0;
  for (const Droplet& d : sim.drops()) {
    EXPECT_GE(d.x_m, 0.0);
    EXPECT_LT(d.x_m, 0.3);
    EXPECT_GE(d.y_m, 0.0);
    EXPECT_LT(d.y_m, 0.2);
    EXPECT_GE(d.volume_m3, 2e-9);
    EXPECT_LE(d.volume_m3, 8e-9);
    mean_x += d.x_m / 200;
  }
  // Uniform on [0, 0.3]: mean 0.15, standard error 0.3 / sqrt(12 * 200) = 0.0061.
  EXPECT_NEAR(mean_x, 0.15, 5 * 0.0061);
}

TEST(Emission, CondensationVolumeIsRateTimesAreaTimesTime) {
  SimParams p = still_pane(0.1, 0.1);
  p.rain.condensation_mm_h = 0.9;
  p.rain.condensation_volume_m3 = 0.01e-9;
  Simulation sim(p);
  for (int f = 0; f < 12; ++f) sim.step_frame();
  // 0.9 mm/h on 0.01 m^2 for 12 / 24 s: 0.9e-3 / 3600 * 0.01 * 0.5 = 1.25e-9 m^3, so 125 drops
  // of 0.01 uL (give or take the one still owed by rounding).
  EXPECT_NEAR(static_cast<double>(sim.budget().emitted_count), 125.0, 1.0);
  EXPECT_NEAR(sim.budget().emitted_m3, 1.25e-9, 0.011e-9);
}

TEST(Emission, RainVolumeIsRateTimesAreaTimesTimeLessOneDrop) {
  SimParams p = still_pane(0.2, 0.2);
  p.rain.rate_mm_h = core::Animated(36.0);
  p.rain.min_diameter_m = 0.5e-3;
  p.rain.max_diameter_m = 2e-3;
  Simulation sim(p);
  for (int f = 0; f < 24; ++f) sim.step_frame();
  // 36 mm/h on 0.04 m^2 for 1 s: 36e-3 / 3600 * 0.04 = 4e-7 m^3. What is not emitted yet is
  // less than the next drop, at most a 2 mm sphere: pi / 6 * (2e-3)^3 = 4.19e-9 m^3.
  const double owed_max = std::acos(-1.0) / 6 * 8e-9;
  EXPECT_LE(sim.budget().emitted_m3, 4e-7);
  EXPECT_GT(sim.budget().emitted_m3, 4e-7 - owed_max);
  EXPECT_GT(sim.budget().emitted_count, 4e-7 / owed_max);  // each drop at most 2 mm across
}

}  // namespace
}  // namespace rivulet::sim
