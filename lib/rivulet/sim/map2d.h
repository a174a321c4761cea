/// @file map2d.h
/// @brief A plain 2-D array of floats over the pane (affinity maps, emit masks, flow maps):
/// how maps reach `sim` without an image library. Storage is image order (row 0 is the top of
/// the pane, as images are stored); lookups take pane-normalised u = x/W, v = y/H (v up).
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

namespace rivulet::sim {

struct Map2D {
  int width = 0, height = 0, channels = 1;
  std::vector<float> values;  ///< width * height * channels, row 0 = top

  bool empty() const { return width <= 0 || height <= 0; }
  float at(int i, int j, int c = 0) const {
    return values[(static_cast<std::size_t>(j) * width + i) * channels + c];
  }
  /// Nearest texel at pane-normalised (u, v), v = 0 at the bottom of the pane.
  float sample(double u, double v, int c = 0) const {
    const int i = std::clamp(static_cast<int>(std::floor(u * width)), 0, width - 1);
    const int j = std::clamp(static_cast<int>(std::floor((1.0 - v) * height)), 0, height - 1);
    return at(i, j, c);
  }
};

}  // namespace rivulet::sim
