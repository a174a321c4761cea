// Whole-simulation rules: a horizontal pane never slides, trails do not depend on substeps,
// the water bookkeeping identity holds, splitting past the max radius, thread-count
// independence.
#include "rivulet/sim/simulation.h"

#include <cmath>

#include "rivulet/sim/rain_catch.h"

#include <gtest/gtest.h>
#include <oneapi/tbb/global_control.h>

namespace rivulet::sim {
namespace {

SimParams window() {
  SimParams p;
  p.pane = {0.3, 0.3, 90, DropsSide::Far, 0.005};
  return p;
}

void expect_budget(const Simulation& sim) {
  const FrameStats s = sim.stats();
  const double held = s.drops_m3 + s.film_m3 + s.budget.evaporated_m3 + s.budget.removed_m3;
  EXPECT_NEAR(held, s.budget.emitted_m3, 1e-12 * s.budget.emitted_m3 + 1e-18)
      << "frame " << s.frame;
}

TEST(Simulation, HorizontalPaneNeverSlides) {
  SimParams p = window();
  p.pane.tilt_deg = 0;
  p.rain.rate_mm_h = core::Animated(50.0);
  p.drops = {{0.15, 0.15, 400e-9, 0, 0}};  // far above any critical mass on a slope
  Simulation sim(p);
  for (int f = 0; f < 24; ++f) {
    sim.step_frame();
    for (const Droplet& d : sim.drops()) {
      ASSERT_FALSE(d.moving) << "drop " << d.id << " frame " << f;
      ASSERT_EQ(d.vx_m_s, 0.0);
      ASSERT_EQ(d.vy_m_s, 0.0);
    }
  }
}

std::vector<double> trail(int substeps) {
  SimParams p = window();
  p.time.substeps = substeps;
  p.surface.heterogeneity = 0;
  p.surface.bead_fraction = 0;
  p.environment.humidity = 1.0;
  p.drops = {{0.0775, 0.28, 20e-9, 0, 0}, {0.2025, 0.25, 14e-9, 0, 0}};
  Simulation sim(p);
  sim.advance_to(24);
  return sim.grid().film_m;
}

TEST(Simulation, TrailsDoNotChangeWhenSubstepsDouble) {
  const std::vector<double> a = trail(8), b = trail(16);
  ASSERT_EQ(a.size(), b.size());
  double total = 0;
  int wet = 0;
  for (std::size_t c = 0; c < a.size(); ++c) {
    EXPECT_NEAR(a[c], b[c], 1e-6 * std::max(a[c], 1e-12)) << "cell " << c;
    total += a[c];
    wet += a[c] > 0 ? 1 : 0;
  }
  EXPECT_GT(wet, 20);  // both drops ran a good way down
  EXPECT_GT(total, 0);
}

TEST(Simulation, BookkeepingOverALongRainyRun) {
  SimParams p = window();
  p.rain.rate_mm_h = core::Animated({{1, 5}, {120, 60}});
  p.wind.vector_m_s = core::AnimatedVec2(1.0, 0.0);
  p.wind.air_m_s = {0.0, 0.0, 3.0};  // towards the camera: onto the far face of the window
  p.environment.humidity = 0.4;
  p.rain.start = StartState::Scatter;
  p.rain.start_count = 50;
  Simulation sim(p);
  for (int f = 0; f < 240; ++f) {
    sim.step_frame();
    expect_budget(sim);
  }
  const FrameStats s = sim.stats();
  EXPECT_GT(s.budget.removed_m3, 0);  // water ran off the pane
  EXPECT_GT(s.budget.evaporated_m3, 0);
  EXPECT_GT(s.film_m3, 0);
  // emitted: 50 start drops of 2-10 uL + rain on 0.09 m^2 rising 5 -> 60 mm/h over the first
  // 5 s (mean 32.5) and held at 60 for the next 5 s, times the window's catch in a 3 m/s wind
  // (rain_catch_test checks that factor by itself; it changes by < 1 % over 5..60 mm/h)
  const double c = mean_catch_factor(rain_geometry(p.pane, p.wind), 30, 0.2e-3, 6e-3);
  const double rain_m3 = c * (32.5 + 60) / 2 * 1e-3 / 3600 * 0.09 * 10;
  EXPECT_NEAR(s.budget.emitted_m3, rain_m3 + 50 * 6e-9, 0.03 * rain_m3);
}

TEST(Simulation, RunningDropsSplitPastTheMaxRadius) {
  SimParams p = window();
  p.surface.max_radius_m = 3e-3;
  p.surface.film_m = 0;  // no trail: the volume stays in drops
  p.surface.trail_min_m3 = 0;
  p.surface.bead_fraction = 0;
  p.environment.humidity = 1.0;
  p.time.substeps = 1;
  p.drops = {{0.15, 0.25, 30e-9, 0, 0}};  // a = 3.6 mm at 45/15
  Simulation sim(p);
  sim.step_frame();
  ASSERT_EQ(sim.drops().size(), 2u);
  EXPECT_EQ(sim.drops()[0].volume_m3, 15e-9);
  EXPECT_EQ(sim.drops()[1].volume_m3, 15e-9);
  EXPECT_GT(sim.drops()[1].y_m, sim.drops()[0].y_m);  // the new half is behind, up the pane
  EXPECT_LE(sim.drops()[1].y_m, 0.25);                // where the drop was, never above
}

TEST(Simulation, SameResultWithOneOrTwoThreads) {
  auto run = [](int threads) {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
    SimParams p = window();
    p.rain.rate_mm_h = core::Animated(30.0);
    p.wind.air_m_s = {0.0, 0.0, 4.0};
    p.rain.start = StartState::Scatter;
    p.rain.start_count = 20000;  // enough drops for the parallel path
    p.rain.start_volume_min_m3 = 0.2e-9;
    p.rain.start_volume_max_m3 = 1e-9;
    Simulation sim(p);
    sim.advance_to(6);
    return sim.snapshot();
  };
  const SimState a = run(1), b = run(2);
  ASSERT_EQ(a.drops.size(), b.drops.size());
  for (std::size_t i = 0; i < a.drops.size(); ++i) {
    ASSERT_EQ(a.drops[i].id, b.drops[i].id);
    ASSERT_EQ(a.drops[i].x_m, b.drops[i].x_m);
    ASSERT_EQ(a.drops[i].volume_m3, b.drops[i].volume_m3);
  }
  EXPECT_EQ(a.film_m, b.film_m);
  EXPECT_EQ(a.budget.evaporated_m3, b.budget.evaporated_m3);
}

}  // namespace
}  // namespace rivulet::sim
