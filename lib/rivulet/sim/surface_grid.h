/// @file surface_grid.h
/// @brief The coarse surface grid of the thesis (section 8, Algorithm 3) over the pane: per cell
/// the film of water left behind (thickness in metres) and the local affinity. Cell (i, j) covers
/// x in [i*cell_w, (i+1)*cell_w), y in [j*cell_h, (j+1)*cell_h): j = 0 is the BOTTOM row (y up).
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

namespace rivulet::sim {

struct SurfaceGrid {
  int cols = 0, rows = 0;
  double width_m = 0, height_m = 0;  ///< the pane
  std::vector<double> film_m;        ///< cols*rows film thickness (m), index j*cols + i
  std::vector<double> affinity;      ///< cols*rows affinity (aff / R, thesis 16.3.1)

  SurfaceGrid() = default;
  SurfaceGrid(int cols_, int rows_, double width, double height, double affinity0 = 1.0)
      : cols(cols_),
        rows(rows_),
        width_m(width),
        height_m(height),
        film_m(static_cast<std::size_t>(cols_) * rows_, 0.0),
        affinity(static_cast<std::size_t>(cols_) * rows_, affinity0) {}

  double cell_width_m() const { return width_m / cols; }
  double cell_height_m() const { return height_m / rows; }
  double cell_area_m2() const { return cell_width_m() * cell_height_m(); }
  std::size_t index(int i, int j) const { return static_cast<std::size_t>(j) * cols + i; }
  bool contains(int i, int j) const { return i >= 0 && j >= 0 && i < cols && j < rows; }
  /// Cell column of x (clamped to the grid).
  int col_of(double x_m) const {
    return std::clamp(static_cast<int>(std::floor(x_m / cell_width_m())), 0, cols - 1);
  }
  /// Cell row of y (clamped; row 0 at the bottom).
  int row_of(double y_m) const {
    return std::clamp(static_cast<int>(std::floor(y_m / cell_height_m())), 0, rows - 1);
  }
  /// Total film volume (m^3).
  double film_volume_m3() const {
    double s = 0;
    for (double f : film_m) s += f;
    return s * cell_area_m2();
  }
};

}  // namespace rivulet::sim
