// The run mask (sim/run_mask.h): where a drop may be, and a running drop stopped by a barrier
// (a window frame) that it would otherwise run past.
#include "rivulet/sim/run_mask.h"

#include <algorithm>

#include <gtest/gtest.h>

#include "rivulet/sim/simulation.h"

namespace rivulet::sim {
namespace {

// Image order (row 0 at the top of the pane): the top half 1 (drops run), the bottom half 0.
Map2D top_half_open(int size) {
  Map2D m;
  m.width = m.height = size;
  m.values.assign(static_cast<std::size_t>(size) * size, 0.0f);
  std::fill(m.values.begin(), m.values.begin() + size * size / 2, 1.0f);
  return m;
}

TEST(RunMask, BarrierWhereTheMaskIsBelowOneHalf) {
  const Map2D mask = top_half_open(4);
  EXPECT_TRUE(may_run_to(mask, 0.15, 0.25, 0.3, 0.3));   // top half
  EXPECT_FALSE(may_run_to(mask, 0.15, 0.05, 0.3, 0.3));  // bottom half
  EXPECT_TRUE(may_run_to(mask, 0.15, -0.01, 0.3, 0.3));  // off the glass: no mask
  EXPECT_TRUE(may_run_to(Map2D{}, 0.15, 0.05, 0.3, 0.3));
  Map2D grey = top_half_open(2);
  grey.values.assign(4, 0.49f);
  EXPECT_FALSE(may_run_to(grey, 0.1, 0.1, 0.3, 0.3));
  grey.values.assign(4, 0.5f);
  EXPECT_TRUE(may_run_to(grey, 0.1, 0.1, 0.3, 0.3));
}

// The lowest drop centre seen in two seconds of one large drop running down a window (a drop
// that ran off the bottom is seen below 0 before it is retired).
double lowest_y_in_2s(const Map2D& run_mask, bool* all_resting = nullptr) {
  SimParams p;
  p.pane = {0.3, 0.3, 90, DropsSide::Far, 0.005};
  p.surface.heterogeneity = 0;
  p.surface.bead_fraction = 0;
  p.environment.humidity = 1.0;
  p.drops = {{0.15, 0.28, 40e-9, 0, 0}};
  SimMaps maps;
  maps.run_mask = run_mask;
  Simulation sim(p, maps);
  double lowest = 1;
  for (int frame = 1; frame <= 48; ++frame) {
    sim.advance_to(frame);
    for (const Droplet& d : sim.drops()) lowest = std::min(lowest, d.y_m);
  }
  bool resting = !sim.drops().empty();
  for (const Droplet& d : sim.drops()) {
    resting = resting && !d.moving && d.vx_m_s == 0 && d.vy_m_s == 0;
  }
  if (all_resting) *all_resting = resting;
  return lowest;
}

TEST(RunMask, ABarrierStopsARunningDrop) {
  const double free_y = lowest_y_in_2s({});
  ASSERT_LT(free_y, 0.15) << "without a mask the drop runs into the lower half";
  bool resting = false;
  const double masked_y = lowest_y_in_2s(top_half_open(4), &resting);
  EXPECT_GE(masked_y, 0.15);         // never past the barrier's edge at half height
  EXPECT_LT(masked_y, 0.15 + 0.01);  // but it ran down to it
  EXPECT_TRUE(resting);
}

}  // namespace
}  // namespace rivulet::sim
