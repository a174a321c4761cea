/// @file surface_props.h
/// @brief What the glass is like at a point (DESIGN.md step 2): the thesis's affinity
/// (16.3.1, Algorithm 5: affinity = aff / R, R the map's 8-bit code value clamped to >= 1,
/// darker = stickier) turned into the contact angles the drop has there. The affinity factor
/// f = affinity / (5 / 128) is 1 for the thesis's aff = 5 on a mid-grey (or absent) map;
/// advancing angles are the material's, the hysteresis theta_a - theta_r scales with sqrt(f)
/// (impurities pin the receding line), and the cap takes the mean of the two.
#pragma once

#include <vector>

#include "rivulet/sim/contact_line.h"
#include "rivulet/sim/map2d.h"
#include "rivulet/sim/params.h"
#include "rivulet/sim/surface_grid.h"

namespace rivulet::sim {

/// Affinity of the thesis's default aff = 5 on a mid-grey map: f = 1 there.
constexpr double kReferenceAffinity = 5.0 / 128.0;

/// Derived properties of the surface at one texel, precomputed once.
struct SurfaceProps {
  double affinity = kReferenceAffinity;  ///< aff / R
  double factor = 1.0;                   ///< f = affinity / kReferenceAffinity
  double advancing_rad = 0, receding_rad = 0, mean_rad = 0;
  double cos_difference = 0;  ///< cos(theta_r) - cos(theta_a), for Furmidge's retention
  double sin_mean = 0;
  double cap_k = 0;            ///< base radius a = cbrt(cap_k V) at the mean angle
  double tan_half = 0;         ///< tan(theta/2) at the mean angle (cap height h = a tan_half)
  double sin_half = 0;         ///< sin(theta/2) at the mean angle (puddle height, puddle.h)
  double evap_shape = 0;       ///< Hu & Larson's 0.27 theta^2 + 1.30 at the mean angle
  double pearl_speed_m_s = 0;  ///< pearling onset (pearling.h: Ca_p = 2 theta_r^3 / 90)
  ShapeAngles shape;           ///< the contact-line shape law's angles (contact_line.h)
};

/// Properties for a given affinity.
SurfaceProps surface_props(const SurfaceParams& surface, double affinity);

/// The affinity code value R (>= 1) from a map value in 0..1 (value x 255, never colour
/// converted), or the gradient.
double affinity_code(double map_value);

/// A raster of SurfaceProps over the pane: the affinity map's resolution (at most 512 texels
/// a side), the built-in gradient's, or the coarse grid's; per-cell heterogeneity (seeded)
/// multiplies the affinity. Row 0 at the BOTTOM, like SurfaceGrid.
class SurfaceField {
 public:
  SurfaceField() = default;
  SurfaceField(const SimParams& params, const Map2D& affinity_map, const SurfaceGrid& grid);

  const SurfaceProps& at(double x_m, double y_m) const {
    int i = static_cast<int>(x_m * inv_texel_w_);
    int j = static_cast<int>(y_m * inv_texel_h_);
    i = i < 0 ? 0 : (i >= cols_ ? cols_ - 1 : i);
    j = j < 0 ? 0 : (j >= rows_ ? rows_ - 1 : j);
    return props_[static_cast<std::size_t>(j) * cols_ + i];
  }
  /// Affinity interpolated bilinearly between texel centres (what a drop sees ahead of it: no
  /// steps at texel edges, equal everywhere on uniform glass).
  double affinity_smooth(double x_m, double y_m) const;
  /// Mean affinity of the texels whose centres lie in each grid cell (fills grid.affinity).
  void fill_grid_affinity(SurfaceGrid& grid) const;
  int cols() const { return cols_; }
  int rows() const { return rows_; }

 private:
  int cols_ = 1, rows_ = 1;
  double width_m_ = 1, height_m_ = 1;
  double inv_texel_w_ = 1, inv_texel_h_ = 1;
  std::vector<SurfaceProps> props_{SurfaceProps{}};
};

/// The built-in gradient as a Map2D of values 0..1 (top-left `from`, bottom-right `to` for
/// the diagonal), 256 x 256.
Map2D gradient_map(AffinityGradient gradient, double from_code, double to_code);

}  // namespace rivulet::sim
