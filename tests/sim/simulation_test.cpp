// Whole-simulation rules: a horizontal pane never slides, trails do not depend on substeps,
// the water bookkeeping identity holds, splitting past the max radius, thread-count
// independence.
#include "rivulet/sim/simulation.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "rivulet/sim/constants.h"
#include "rivulet/sim/contact_line.h"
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

// A drop running down a window is longer than wide along its motion, with the steep front ahead
// (contact_line.h), and the film it leaves is about as wide as it is (issue: "the trail behind a
// drop is about as wide as the drop"), measured across the texel rows it crossed last.
TEST(Simulation, ARunningDropIsLongerThanWideAndLeavesATrailAsWideAsItself) {
  SimParams p = window();
  p.surface.heterogeneity = 0;
  p.surface.meander = 0;
  p.environment.humidity = 1.0;
  p.drops = {{0.15, 0.28, 30e-9, 0, 0}};
  Simulation sim(p);
  sim.advance_to(8);
  ASSERT_GE(sim.drops().size(), 1u);  // it and the pearls it shed behind it
  const Droplet& d = *std::max_element(
      sim.drops().begin(), sim.drops().end(),
      [](const Droplet& a, const Droplet& b) { return a.volume_m3 < b.volume_m3; });
  ASSERT_TRUE(d.moving);
  const Footprint fp(d.shape, d.id);
  EXPECT_LT(d.shape.axis_y, -0.999);
  EXPECT_GT(fp.length() / fp.width(), 1.1);
  EXPECT_LT(d.shape.front, d.shape.rear);
  const double drop_width_m = sim.base_radius_m(d) * fp.width();
  const FilmLayer& f = sim.film();
  const double texel = f.texel_m();
  const int j_drop = static_cast<int>(d.y_m / texel);
  const int j_start = static_cast<int>(0.28 / texel);
  ASSERT_GT(j_start - j_drop, 100);  // it ran more than 5 cm
  std::vector<double> widths;
  for (int j = j_drop + 20; j < j_drop + 60; ++j) {
    int wet = 0;
    for (int i = 0; i < f.cols(); ++i) wet += f.at(i, j) > 0 ? 1 : 0;
    widths.push_back(wet * texel);
  }
  std::sort(widths.begin(), widths.end());
  const double trail_m = widths[widths.size() / 2];
  EXPECT_LE(trail_m, drop_width_m + texel) << "drop " << drop_width_m * 1e3 << " mm";
  EXPECT_GE(trail_m, 0.8 * drop_width_m) << "drop " << drop_width_m * 1e3 << " mm";
}

// Two touching drops on a flat pane become one stretched drop that relaxes over a few contact-
// line times (15 ms here: watched at 240 frames a second) instead of popping round, and stays a
// little long where the glass pins it.
TEST(Simulation, MergedDropsRelaxInsteadOfPopping) {
  SimParams p = window();
  p.pane.tilt_deg = 0;
  p.time.fps = 240;
  p.time.substeps = 8;
  p.surface.shape_noise = 0;
  p.surface.heterogeneity = 0;
  p.environment.humidity = 1.0;
  const double a =
      std::cbrt(6 * 5e-9 / (kPi * std::tan(kPi / 12) * (3 + std::pow(std::tan(kPi / 12), 2))));
  p.drops = {{0.15, 0.15, 5e-9, 0, 0}, {0.15 + 1.98 * a, 0.15, 5e-9, 0, 0}};
  Simulation sim(p);
  std::vector<double> aspect;
  for (int f = 0; f < 40; ++f) {
    sim.step_frame();
    ASSERT_EQ(sim.drops().size(), 1u);
    const Footprint fp(sim.drops()[0].shape, 1);
    aspect.push_back(fp.length() / fp.width());
    EXPECT_LT(std::abs(sim.drops()[0].shape.axis_x), 1.0 + 1e-12);
  }
  EXPECT_GT(aspect.front(), 1.3);  // still long one frame after touching
  for (std::size_t k = 1; k < aspect.size(); ++k) EXPECT_LE(aspect[k], aspect[k - 1] + 1e-12);
  EXPECT_GT(aspect.back(), 1.0);
  EXPECT_LT(aspect.back(), aspect.front());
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
  const FilmLayer& f = sim.film();
  std::vector<double> texels(static_cast<std::size_t>(f.cols()) * f.rows());
  for (int j = 0; j < f.rows(); ++j)
    for (int i = 0; i < f.cols(); ++i)
      texels[static_cast<std::size_t>(j) * f.cols() + i] = f.at(i, j);
  return texels;
}

// The film is laid per unit length of path, so halving the substeps changes the trails only as
// much as it moves the paths: the same water, on nearly the same texels.
TEST(Simulation, TrailsDoNotChangeWhenSubstepsDouble) {
  const std::vector<double> a = trail(8), b = trail(16);
  ASSERT_EQ(a.size(), b.size());
  double total_a = 0, total_b = 0;
  int wet_a = 0, wet_both = 0, wet_either = 0;
  for (std::size_t c = 0; c < a.size(); ++c) {
    total_a += a[c];
    total_b += b[c];
    wet_a += a[c] > 0 ? 1 : 0;
    wet_both += a[c] > 0 && b[c] > 0 ? 1 : 0;
    wet_either += a[c] > 0 || b[c] > 0 ? 1 : 0;
  }
  EXPECT_GT(wet_a, 2000);  // both drops ran a good way down (0.5 mm texels)
  EXPECT_NEAR(total_a, total_b, 0.02 * total_a);
  EXPECT_GT(static_cast<double>(wet_both) / wet_either, 0.9);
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
  EXPECT_EQ(a.film_tiles, b.film_tiles);
  EXPECT_EQ(a.film_texels, b.film_texels);
  EXPECT_EQ(a.budget.evaporated_m3, b.budget.evaporated_m3);
}

}  // namespace
}  // namespace rivulet::sim
