/// @file water_field.h
/// @brief The water the compositor shades, in pane space (one texel per AOV pixel, the AOV
/// raster convention of DESIGN.md "Units and coordinates"), as float planes: coverage,
/// thickness, the unit water-surface normal, film wetness and the slope of the film's thickness
/// (the current frame's film, water_film.h), and how much of the coverage is trail (frame
/// blending, thesis 13.5) rather than the current frame's drops. Built by trails.h from the AOV
/// planes, which it takes over (no copy).
#pragma once

#include <cstddef>
#include <vector>

namespace rivulet::comp {

/// The water at one point.
struct WaterTexel {
  float coverage = 0;            ///< 0-1: alpha of the water (current drops over trails)
  float thickness_m = 0;         ///< water height above the glass
  float nx = 0, ny = 0, nz = 1;  ///< unit normal, water to air, world space
  float wetness = 0;             ///< 0-1 film wetness
  float film_gx = 0,
        film_gy = 0;  ///< slope of the film's thickness (pane axes, y up), 0 under drops
  float trail = 0;    ///< share of `coverage` that is trail, 0-1
};

/// Planes of width x height texels, row 0 at the top of a pane of pane_width_m x pane_height_m.
/// `wetness`, `film_gx`/`film_gy` and `trail` may be empty (no film, a flat film, no trails).
class WaterField {
 public:
  WaterField() = default;
  /// All planes allocated, dry.
  WaterField(int width, int height, double pane_width_m, double pane_height_m);

  int width() const { return width_; }
  int height() const { return height_; }
  double pane_width_m() const { return pane_width_m_; }
  double pane_height_m() const { return pane_height_m_; }
  std::size_t index(int i, int j) const { return static_cast<std::size_t>(j) * width_ + i; }

  WaterTexel at(int i, int j) const;
  void set(int i, int j, const WaterTexel& t);
  /// Bilinear sample at pane point (x, y); outside the pane the glass is dry. The normal is
  /// renormalised. Texels with no water do not pull the normal or thickness of wet ones.
  WaterTexel sample(double x_m, double y_m) const;
  /// True when texel (i, j) holds water or film.
  bool wet(int i, int j) const {
    const std::size_t k = index(i, j);
    return coverage[k] > 0 || (!wetness.empty() && wetness[k] > 0);
  }

  std::vector<float> coverage, thickness_m, nx, ny, nz, wetness, film_gx, film_gy, trail;

 private:
  int width_ = 0, height_ = 0;
  double pane_width_m_ = 0, pane_height_m_ = 0;

 public:
  /// A field with the given size and no planes (the caller fills them, each width x height).
  static WaterField empty(int width, int height, double pane_width_m, double pane_height_m);
};

}  // namespace rivulet::comp
