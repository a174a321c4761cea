/// @file raster_spec.h
/// @brief The pane raster every AOV uses (DESIGN.md "Units and coordinates"): pixel (i, j), j = 0
/// the TOP row, has its centre at x = (i + 0.5) W / width, y = H - (j + 0.5) H / height.
#pragma once

namespace rivulet::field {

struct RasterSpec {
  int width = 0, height = 0;                   ///< pixels
  double pane_width_m = 0, pane_height_m = 0;  ///< W, H

  double pixel_width_m() const { return pane_width_m / width; }
  double pixel_height_m() const { return pane_height_m / height; }
  /// Pane x of the centre of column i.
  double x_of_col(int i) const { return (i + 0.5) * pane_width_m / width; }
  /// Pane y of the centre of row j (row 0 at the top).
  double y_of_row(int j) const { return pane_height_m - (j + 0.5) * pane_height_m / height; }
  /// Continuous column coordinate of pane x (column i spans [i, i+1)).
  double col_of_x(double x_m) const { return x_m / pane_width_m * width; }
  /// Continuous row coordinate of pane y (row j spans [j, j+1), row 0 at the top).
  double row_of_y(double y_m) const { return (pane_height_m - y_m) / pane_height_m * height; }
  bool valid() const { return width > 0 && height > 0 && pane_width_m > 0 && pane_height_m > 0; }
};

}  // namespace rivulet::field
