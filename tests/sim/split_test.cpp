// Splitting (thesis Algorithm 4) and pearling conserve volume and shed only behind a running
// drop; on a whole pane, no drop on a tilted pane without wind ever gets above where water was.
#include "rivulet/sim/split.h"

#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "rivulet/sim/simulation.h"

namespace rivulet::sim {
namespace {

TEST(Split, HalvesAlongThePath) {
  Droplet d;
  d.id = 3;
  d.x_m = 0.1;
  d.y_m = 0.1;
  d.vy_m_s = -0.05;
  d.volume_m3 = 40e-9;
  d.moving = true;
  const double cap_k = 2.0;
  const Droplet other = split_in_two(d, cap_k, 9);
  EXPECT_EQ(d.volume_m3, 20e-9);
  EXPECT_EQ(other.volume_m3, 20e-9);
  EXPECT_EQ(other.id, 9u);
  const double a = std::cbrt(cap_k * 20e-9);
  EXPECT_EQ(other.y_m, 0.1);                 // the rear half where the drop was
  EXPECT_NEAR(0.1 - d.y_m, 2.1 * a, 1e-15);  // the front half on down its path, discs apart
  EXPECT_EQ(other.x_m, 0.1);
  EXPECT_EQ(other.vy_m_s, d.vy_m_s);  // momentum kept by both halves
}

TEST(Split, PearlIsAFractionLeftAtRestBehind) {
  Droplet d;
  d.x_m = 0.1;
  d.y_m = 0.1;
  d.vx_m_s = 0.03;
  d.vy_m_s = -0.04;
  d.volume_m3 = 10e-9;
  d.moving = true;
  const Droplet bead = shed_bead(d, 0.05, 2.0, 4);
  EXPECT_NEAR(bead.volume_m3 + d.volume_m3, 10e-9, 1e-24);
  EXPECT_NEAR(bead.volume_m3, 0.5e-9, 1e-24);
  EXPECT_FALSE(bead.moving);
  EXPECT_LT(bead.x_m, d.x_m);  // opposite to the velocity (0.6, -0.8)
  EXPECT_GT(bead.y_m, d.y_m);
  EXPECT_NEAR((bead.y_m - d.y_m) / (d.x_m - bead.x_m), 0.8 / 0.6, 1e-9);
}

// The reported bug: a 36 uL drop on a 30 degree pane of 45/15 glass split in its first frame
// and one half landed 7 mm above the start. Now it stays whole (at rest, or running down).
TEST(Split, ARestingDropNeverSplits) {
  SimParams p;
  p.pane = {0.2, 0.2, 30, DropsSide::Far, 0.005};
  p.environment.humidity = 1.0;
  p.drops = {{0.1, 0.15, 36e-9, 0, 0}};
  Simulation sim(p);
  sim.step_frame();
  ASSERT_GE(sim.drops().size(), 1u);
  EXPECT_LE(sim.drops()[0].y_m, 0.15);
  for (const Droplet& d : sim.drops()) EXPECT_LE(d.y_m, 0.15) << d.id;
  p.pane.tilt_deg = 0;  // flat: a 400 uL puddle stays one puddle
  p.drops = {{0.1, 0.1, 400e-9, 0, 0}};
  Simulation flat(p);
  flat.advance_to(24);
  EXPECT_EQ(flat.drops().size(), 1u);
}

// Across seeds, tilts and sizes, with the pearling and the art-direction split on: every drop
// stays at or below the highest point water started at.
TEST(Split, NoDropClimbsWithoutWind) {
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    for (double tilt : {20.0, 45.0, 90.0, 150.0}) {
      SimParams p;
      p.seed = seed;
      p.pane = {0.15, 0.15, tilt, DropsSide::Far, 0.005};
      p.surface.advancing_deg = 45;
      p.surface.receding_deg = 15;
      p.surface.max_radius_m = 3e-3;
      p.surface.heterogeneity = 0.3;
      p.rain.start = StartState::Scatter;
      p.rain.start_count = 60;
      p.rain.start_volume_min_m3 = 2e-9;
      p.rain.start_volume_max_m3 = 80e-9;
      p.time.substeps = 4;
      Simulation sim(p);
      double top = 0;
      for (const Droplet& d : sim.drops()) top = std::max(top, d.y_m);
      for (int f = 0; f < 24; ++f) {
        sim.step_frame();
        for (const Droplet& d : sim.drops()) {
          ASSERT_LE(d.y_m, top + 1e-12)
              << "seed " << seed << " tilt " << tilt << " frame " << f << " drop " << d.id;
        }
      }
    }
  }
}

}  // namespace
}  // namespace rivulet::sim
