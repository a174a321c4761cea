// The water film as a thin refracting, scattering layer of water on the glass. See water_film.h.
#include "rivulet/comp/water_film.h"

#include <algorithm>
#include <cmath>

#include "rivulet/comp/optics/optics.h"

namespace rivulet::comp {

double film_px_per_radian(const PaneGeometry& geometry, double scene_distance_m) {
  const Vec2 a = geometry.pixel_to_pane(0, 0), b = geometry.pixel_to_pane(1, 0);
  const double d = geometry.pane_distance_m();
  const double beyond = std::max(0.0, 1.0 - d / scene_distance_m);
  return d / std::abs(b.x - a.x) * beyond;
}

Vec2 film_shift_px(const WaterTexel& w, double px_per_radian, double strength) {
  const double k = (kIorWater - kIorAir) * px_per_radian * strength;
  return Vec2(w.film_gx * k, -w.film_gy * k);  // pane y runs up, image y down
}

float film_transmittance(float wetness, double strength) {
  constexpr double kScatterAtFull = (2 * M_PI * (kIorWater - kIorAir) * kFilmRoughnessShare *
                                     kFilmWetnessThicknessM / kFilmWavelengthM) *
                                    (2 * M_PI * (kIorWater - kIorAir) * kFilmRoughnessShare *
                                     kFilmWetnessThicknessM / kFilmWavelengthM);
  const double scatter = strength * kScatterAtFull * wetness * wetness;
  return static_cast<float>(std::max(0.0, 1.0 - scatter));
}

}  // namespace rivulet::comp
