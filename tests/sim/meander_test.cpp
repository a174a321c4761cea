// Meandering: thesis Algorithm 2, cases A, B and C over a fan of headings, and on a whole pane
// headings that take continuous values (no value holds more than a few percent of the steps).
#include "rivulet/sim/meander.h"

#include <cmath>
#include <map>

#include <gtest/gtest.h>

#include "rivulet/sim/simulation.h"

namespace rivulet::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kVertical = kPi / 2;
const double kMax = std::atan(0.3);  // 16.7 degrees, the default surface.meander

// A fan at the jitter 0: offsets -max, -max/2, 0, max/2, max (index 2 is straight ahead).
MeanderFan fan(std::array<double, 5> film, std::array<double, 5> affinity = {1, 1, 1, 1, 1}) {
  MeanderFan f;
  const auto offsets = meander_offsets_rad(kMax, 0.0);
  for (int k = 0; k < 5; ++k) f[k] = {offsets[k], film[k], affinity[k], true};
  return f;
}

TEST(Meander, OffsetsSpanTheFanAndShiftWithTheJitter) {
  const auto a = meander_offsets_rad(kMax, 0.0);
  EXPECT_DOUBLE_EQ(a[0], -kMax);
  EXPECT_DOUBLE_EQ(a[2], 0.0);
  EXPECT_DOUBLE_EQ(a[4], kMax);
  const auto b = meander_offsets_rad(kMax, 0.25);
  EXPECT_NEAR(b[2], 0.25 * kMax / 2, 1e-15);  // a quarter of the spacing max/2
}

TEST(Meander, CaseAGoesToTheOnlyWetHeading) {
  EXPECT_EQ(choose_heading(fan({1e-6, 0, 0, 0, 0}), kVertical, kMax), 0);
  EXPECT_EQ(choose_heading(fan({0, 0, 1e-6, 0, 0}), kVertical, kMax), 2);
  EXPECT_EQ(choose_heading(fan({0, 0, 0, 1e-6, 0}, {1, 9, 1, 1, 1}), kVertical, kMax), 3);
}

TEST(Meander, CaseBPrefersStraightThenMoreWater) {
  EXPECT_EQ(choose_heading(fan({5e-6, 0, 1e-6, 0, 5e-6}), kVertical, kMax), 2);
  EXPECT_EQ(choose_heading(fan({2e-6, 0, 0, 0, 5e-6}), kVertical, kMax), 4);
  EXPECT_EQ(choose_heading(fan({7e-6, 0, 0, 0, 5e-6}), kVertical, kMax), 0);
}

TEST(Meander, CaseCFollowsTheDecisionFactors) {
  // w1 = 1 ahead, 0.975 at the fan's edge, 0.9875 halfway, at 90 degrees
  EXPECT_DOUBLE_EQ(meander_w1(kVertical, kMax, kMax), 0.975);
  EXPECT_DOUBLE_EQ(meander_w1(kVertical, -kMax / 2, kMax), 0.9875);
  EXPECT_DOUBLE_EQ(meander_w1(0.0, kMax, kMax), 1.0);
  EXPECT_EQ(choose_heading(fan({0, 0, 0, 0, 0}, {1.02, 1, 1, 1, 1}), kVertical, kMax), 2);
  EXPECT_EQ(choose_heading(fan({0, 0, 0, 0, 0}, {1.03, 1, 1, 1, 1}), kVertical, kMax), 0);
  EXPECT_EQ(choose_heading(fan({0, 0, 0, 0, 0}, {1, 1, 1, 1.02, 1}), kVertical, kMax), 3);
}

TEST(Meander, FilmBelowTheThresholdIsDryAndEdgesAreNeverChosen) {
  EXPECT_EQ(choose_heading(fan({kWetFilm_m / 2, 0, 0, 0, 0}, {1, 1, 1, 1, 2}), kVertical, kMax), 4);
  MeanderFan f = fan({0, 0, 0, 0, 0}, {5, 1, 1, 1, 1});
  f[0].exists = false;
  EXPECT_EQ(choose_heading(f, kVertical, kMax), 2);
}

// Drops running down an aged window: the angle of their velocity, in 0.1 degree bins over every
// substep of every running drop, never piles up on a few values (the old three headings held
// nearly all steps). The velocity turns with the heading, so this is what a viewer sees.
TEST(Meander, HeadingsAreContinuous) {
  SimParams p;
  p.pane = {0.3, 0.3, 90, DropsSide::Far, 0.005};
  p.surface.heterogeneity = 0.3;
  p.environment.humidity = 1.0;
  for (int k = 0; k < 12; ++k) p.drops.push_back({0.02 + 0.025 * k, 0.28, 30e-9, 0, 0});
  p.time.substeps = 4;
  Simulation sim(p);
  std::map<long, int> bins;
  int steps = 0;
  for (int f = 0; f < 36; ++f) {
    sim.step_frame();
    for (const Droplet& d : sim.drops()) {
      if (!d.moving || std::hypot(d.vx_m_s, d.vy_m_s) < 1e-4) continue;
      bins[std::lround(std::atan2(d.vy_m_s, d.vx_m_s) * 1800 / kPi)] += 1;
      ++steps;
    }
  }
  ASSERT_GT(steps, 200);
  int most = 0;
  for (const auto& [bin, n] : bins) most = std::max(most, n);
  EXPECT_LT(most, 0.04 * steps) << "of " << steps << " steps in " << bins.size() << " bins";
  EXPECT_GT(bins.size(), 40u);
}

}  // namespace
}  // namespace rivulet::sim
