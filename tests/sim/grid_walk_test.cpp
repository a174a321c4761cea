// The cells a step crosses, in order.
#include "rivulet/sim/grid_walk.h"

#include <utility>
#include <vector>

#include <gtest/gtest.h>

namespace rivulet::sim {
namespace {

TEST(GridWalk, StraightDownCrossesEachRow) {
  const SurfaceGrid g(10, 10, 1.0, 1.0);
  std::vector<std::pair<int, int>> cells;
  walk_cells(g, 0.55, 0.95, 0.55, 0.62, [&](int i, int j) { cells.emplace_back(i, j); });
  EXPECT_EQ(cells, (std::vector<std::pair<int, int>>{{5, 8}, {5, 7}, {5, 6}}));
}

TEST(GridWalk, DiagonalGoesThroughSides) {
  const SurfaceGrid g(4, 4, 1.0, 1.0);
  std::vector<std::pair<int, int>> cells;
  walk_cells(g, 0.1, 0.9, 0.6, 0.3, [&](int i, int j) { cells.emplace_back(i, j); });
  // from (0,3) to (2,1): x crosses 0.25 at t = 0.3, 0.5 at t = 0.8; y crosses 0.75 at t = 0.25,
  // 0.5 at t = 0.667
  EXPECT_EQ(cells, (std::vector<std::pair<int, int>>{{0, 2}, {1, 2}, {1, 1}, {2, 1}}));
}

TEST(GridWalk, StopsAtThePaneEdgeAndIgnoresStayingPut) {
  const SurfaceGrid g(4, 4, 1.0, 1.0);
  int n = 0;
  EXPECT_EQ(walk_cells(g, 0.1, 0.1, 0.12, 0.11, [&](int, int) { ++n; }), 0);
  EXPECT_EQ(walk_cells(g, 0.1, 0.3, 0.1, -0.5, [&](int, int) { ++n; }), 1);  // (0,0) then off
  EXPECT_EQ(n, 1);
}

}  // namespace
}  // namespace rivulet::sim
