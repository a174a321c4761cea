/// @file grid_walk.h
/// @brief The coarse-grid cells a drop crosses in a step (Amanatides & Woo 1987 traversal), so
/// that deposit, pick-up and meander happen once per cell entered whatever the substep.
#pragma once

#include "rivulet/sim/surface_grid.h"

namespace rivulet::sim {

/// Calls enter(i, j) for every cell the segment (x0, y0) -> (x1, y1) enters after its start
/// cell, in order, while inside the pane. Returns the number of cells entered.
template <class F>
int walk_cells(const SurfaceGrid& g, double x0, double y0, double x1, double y1, F&& enter) {
  const double cw = g.cell_width_m(), ch = g.cell_height_m();
  int i = g.col_of(x0), j = g.row_of(y0);
  const int i_end = static_cast<int>(std::floor(x1 / cw)),
            j_end = static_cast<int>(std::floor(y1 / ch));
  if (i == i_end && j == j_end) return 0;
  const double dx = x1 - x0, dy = y1 - y0;
  const int si = dx > 0 ? 1 : (dx < 0 ? -1 : 0), sj = dy > 0 ? 1 : (dy < 0 ? -1 : 0);
  const double inf = 1e300;
  double t_max_x = si == 0 ? inf : ((si > 0 ? (i + 1) * cw : i * cw) - x0) / dx;
  double t_max_y = sj == 0 ? inf : ((sj > 0 ? (j + 1) * ch : j * ch) - y0) / dy;
  const double t_dx = si == 0 ? inf : cw / std::abs(dx), t_dy = sj == 0 ? inf : ch / std::abs(dy);
  int entered = 0;
  for (int guard = 0; guard < g.cols + g.rows + 4; ++guard) {
    if (t_max_x < t_max_y) {
      if (t_max_x > 1.0) break;
      i += si;
      t_max_x += t_dx;
    } else {
      if (t_max_y > 1.0) break;
      j += sj;
      t_max_y += t_dy;
    }
    if (!g.contains(i, j)) break;
    enter(i, j);
    ++entered;
    if (i == i_end && j == j_end) break;
  }
  return entered;
}

}  // namespace rivulet::sim
