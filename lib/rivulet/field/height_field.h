/// @file height_field.h
/// @brief The one water height field h(x, y) above the glass (metres) that every per-frame output
/// is derived from (DESIGN.md "Per-frame outputs"): the drops' spherical caps, smooth-unioned where
/// close drops reach for each other (the thesis's blobby merging look, 17.3), plus the film of the
/// surface grid. The AOVs (thickness, mask, normals) and the VDB level set all sample this field,
/// so they agree with each other.
///
/// Each drop's cap height z(r) is extended below zero outside its rim along the tangent cone
/// (f(r) = -tan(theta) (r - a) for r > a, C1 at the rim). The drops' functions are folded with a
/// polynomial smooth maximum whose blend width is `blend_fraction` of the smaller drop's base
/// radius (as a height, blend_fraction * a * tan(theta)); the result is clamped at 0. A lone drop
/// keeps its exact cap; two drops whose rims are closer than about blend_fraction/2 radii are
/// joined by a bridge of water. A drop whose contact line is not round (sim/contact_line.h) has
/// the same profile along every ray from its centre, scaled to the contact radius in that
/// direction, so its volume is the round cap's. Film: the fine film's thickness interpolated
/// bilinearly between texel centres (sim/film_layer.h).
#pragma once

#include <cmath>
#include <vector>

#include "rivulet/field/drop_index.h"
#include "rivulet/field/raster_spec.h"
#include "rivulet/sim/contact_line.h"
#include "rivulet/sim/droplet.h"
#include "rivulet/sim/film_layer.h"

namespace rivulet::field {

struct HeightFieldOptions {
  /// Smooth-union blend width as a fraction of the smaller drop's base radius
  /// (surface.merge_blend).
  double blend_fraction = 0.6;
};

/// One drop's cap, prepared for evaluation (all metres).
struct CapShape {
  double x_m = 0, y_m = 0;
  double footprint_m = 0;      ///< radius of the wetted disc seen from above (a; R when theta > 90)
  double sphere_radius_m = 0;  ///< R
  double height_m = 0;         ///< apex height h
  double rim_height_m = 0;     ///< f at the footprint radius (0 unless theta > 90 degrees)
  double slope = 0;            ///< |df/dr| of the extension outside the footprint
  double blend_m = 0;          ///< smooth-union width (a height)
  double reach_m = 0;          ///< beyond this distance the drop cannot change the field
  double round_reach_m = 0;    ///< the reach of its round cap (before the outline)
  sim::Footprint outline;      ///< the contact line's radius per direction, over footprint_m
};

/// The field and its gradient at one point.
struct WaterSample {
  double cap_field_m = -HUGE_VAL;   ///< signed caps field: > 0 on a drop, < 0 outside
  double cap_dx = 0, cap_dy = 0;    ///< its gradient
  double film_m = 0;                ///< film thickness
  double film_dx = 0, film_dy = 0;  ///< its gradient
  int drop = -1;                    ///< drop whose own cap is highest here (-1: none in reach)

  /// Caps (clamped at 0) plus film: the water's thickness above the glass.
  double height_m() const { return (cap_field_m > 0 ? cap_field_m : 0.0) + film_m; }
  /// Gradient of height_m().
  double height_dx() const { return (cap_field_m > 0 ? cap_dx : 0.0) + film_dx; }
  double height_dy() const { return (cap_field_m > 0 ? cap_dy : 0.0) + film_dy; }
};

/// The water height field of one frame. Holds references to `drops` and `film`, which must
/// outlive it. Thread-safe for concurrent sampling.
class HeightField {
 public:
  /// `film` may be null or empty (no film). Drops with no volume are ignored.
  HeightField(const std::vector<sim::Droplet>& drops, const sim::FilmLayer* film,
              HeightFieldOptions options = {});

  /// Field, gradient, film and dominant drop at pane point (x, y).
  WaterSample sample(double x_m, double y_m) const;
  /// Water thickness above the glass at (x, y): caps (smooth-unioned, >= 0) plus film, metres.
  double water_height_m(double x_m, double y_m) const { return sample(x_m, y_m).height_m(); }
  /// Caps only (no film), >= 0.
  double cap_height_m(double x_m, double y_m) const;
  /// Fills the caps part of `s` (cap_field_m, cap_dx, cap_dy, drop) at (x, y).
  void sample_caps(double x_m, double y_m, WaterSample& s) const;
  /// Fills the film part of `s` (film_m, film_dx, film_dy) at (x, y).
  void sample_film(double x_m, double y_m, WaterSample& s) const;
  /// The film (null when none).
  const sim::FilmLayer* film() const { return film_; }

  const std::vector<sim::Droplet>& drops() const { return *drops_; }
  /// The prepared caps, same indices as drops().
  const std::vector<CapShape>& caps() const { return caps_; }
  /// The spatial index (its bounding box bounds every point with cap water).
  const DropIndex& index() const { return index_; }
  const HeightFieldOptions& options() const { return options_; }

 private:
  const std::vector<sim::Droplet>* drops_;
  const sim::FilmLayer* film_;
  HeightFieldOptions options_;
  std::vector<CapShape> caps_;
  DropIndex index_;
};

/// The caps of one drop from its volume and contact angle (exposed for tests and the VDB writer).
CapShape cap_shape(const sim::Droplet& drop, const HeightFieldOptions& options);

/// water_height_m at every pixel centre of `raster`, row 0 at the top (parallel over rows).
std::vector<float> rasterise_water_height(const HeightField& field, const RasterSpec& raster);

}  // namespace rivulet::field
