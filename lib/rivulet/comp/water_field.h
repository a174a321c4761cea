/// @file water_field.h
/// @brief The water the compositor shades, in pane space (one texel per AOV pixel, the AOV
/// raster convention of DESIGN.md "Units and coordinates"): coverage, thickness, the unit
/// water-surface normal, film wetness, and how much of the coverage is trail (frame blending,
/// thesis 13.5) rather than the current frame's drops. Built by trails.h from AOV planes.
#pragma once

#include <cstddef>
#include <vector>

namespace rivulet::comp {

struct WaterTexel {
  float coverage = 0;            ///< 0-1: alpha of the water (current drops over trails)
  float thickness_m = 0;         ///< water height above the glass
  float nx = 0, ny = 0, nz = 1;  ///< unit normal, water to air, world space
  float wetness = 0;             ///< 0-1 film wetness
  float trail = 0;               ///< share of `coverage` that is trail, 0-1
  float pad = 0;
};

/// Texels of the current frame's AOV raster over a pane of pane_width_m x pane_height_m.
class WaterField {
 public:
  WaterField() = default;
  WaterField(int width, int height, double pane_width_m, double pane_height_m)
      : width_(width),
        height_(height),
        pane_width_m_(pane_width_m),
        pane_height_m_(pane_height_m),
        texels_(static_cast<std::size_t>(width) * height) {}

  int width() const { return width_; }
  int height() const { return height_; }
  double pane_width_m() const { return pane_width_m_; }
  double pane_height_m() const { return pane_height_m_; }
  WaterTexel& at(int i, int j) { return texels_[static_cast<std::size_t>(j) * width_ + i]; }
  const WaterTexel& at(int i, int j) const {
    return texels_[static_cast<std::size_t>(j) * width_ + i];
  }
  std::vector<WaterTexel>& texels() { return texels_; }
  const std::vector<WaterTexel>& texels() const { return texels_; }

  /// Bilinear sample at pane point (x, y); outside the pane the glass is dry. The normal is
  /// renormalised. Texels with no water do not pull the normal or thickness of wet ones.
  WaterTexel sample(double x_m, double y_m) const;
  /// True when none of the four texels around pane point (x, y) holds water or film.
  bool dry_at(double x_m, double y_m) const;
  /// True when no texel holds water or film.
  bool all_dry() const;

 private:
  int width_ = 0, height_ = 0;
  double pane_width_m_ = 0, pane_height_m_ = 0;
  std::vector<WaterTexel> texels_;
};

}  // namespace rivulet::comp
