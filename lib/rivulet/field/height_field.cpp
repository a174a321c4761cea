// The water height field: spherical caps (DESIGN.md "Simulation model") smooth-unioned as the
// thesis's blobby shader merged drops (17.3), drawn through each drop's contact line
// (sim/contact_line.h), plus the fine film (sim/film_layer.h).
#include "rivulet/field/height_field.h"

#include <algorithm>
#include <cmath>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "rivulet/sim/cap.h"

namespace rivulet::field {

namespace {
constexpr double kHalfPi = 1.57079632679489661923;
/// Steepest slope of a cap's extension and of its flank near an overhang (about 84 degrees).
constexpr double kMaxSlope = 10.0;
constexpr double kMaxFlankSlope = 1e3;
/// Angle step (rad) of the outline's derivative along the contact line.
constexpr double kTurn = 1e-4;
}  // namespace

CapShape cap_shape(const sim::Droplet& drop, const HeightFieldOptions& options) {
  CapShape s;
  s.x_m = drop.x_m;
  s.y_m = drop.y_m;
  if (!(drop.volume_m3 > 0) || !std::isfinite(drop.x_m) || !std::isfinite(drop.y_m)) return s;
  const sim::Cap cap = sim::cap_from_volume(drop.volume_m3, drop.contact_angle_rad);
  const double a = cap.base_radius_m, R = cap.sphere_radius_m;
  s.sphere_radius_m = R;
  s.height_m = cap.height_m;
  if (drop.contact_angle_rad <= kHalfPi) {
    s.footprint_m = a;
    s.rim_height_m = 0;
    s.slope = std::min(kMaxSlope, a / std::sqrt(std::max(R * R - a * a, 1e-300)));
  } else {
    s.footprint_m = R;
    s.rim_height_m = cap.height_m - R;
    s.slope = kMaxSlope;
  }
  s.blend_m = options.blend_fraction * s.footprint_m * s.slope;
  s.outline = sim::Footprint(drop.shape, drop.id);
  s.round_reach_m = s.footprint_m + (s.rim_height_m + s.blend_m) / s.slope;
  s.reach_m = s.round_reach_m * s.outline.max_radius();
  return s;
}

HeightField::HeightField(const std::vector<sim::Droplet>& drops, const sim::FilmLayer* film,
                         HeightFieldOptions options)
    : drops_(&drops), film_(film && !film->empty() ? film : nullptr), options_(options) {
  caps_.resize(drops.size());
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, drops.size(), 1024),
                    [&](const tbb::blocked_range<std::size_t>& r) {
                      for (std::size_t i = r.begin(); i != r.end(); ++i)
                        caps_[i] = cap_shape(drops[i], options_);
                    });
  std::vector<Disc> discs;
  discs.reserve(drops.size());
  for (const CapShape& c : caps_) discs.push_back({c.x_m, c.y_m, c.reach_m});
  index_ = DropIndex(discs);
}

void HeightField::sample_film(double x_m, double y_m, WaterSample& s) const {
  if (film_) s.film_m = film_->sample(x_m, y_m, &s.film_dx, &s.film_dy);
}

WaterSample HeightField::sample(double x_m, double y_m) const {
  WaterSample s;
  sample_film(x_m, y_m, s);
  sample_caps(x_m, y_m, s);
  return s;
}

void HeightField::sample_caps(double x_m, double y_m, WaterSample& s) const {
  const auto [begin, end] = index_.candidates(x_m, y_m);
  double blend_dom = 0, field_dom = -HUGE_VAL;
  for (const std::uint32_t* it = begin; it != end; ++it) {
    const CapShape& c = caps_[*it];
    const double dx = x_m - c.x_m, dy = y_m - c.y_m;
    const double r2 = dx * dx + dy * dy;
    if (r2 >= c.reach_m * c.reach_m) continue;
    const double r_true = std::sqrt(r2);
    // along each ray the round cap's profile, scaled to the contact radius there: the round
    // cap's radius r = r_true / outline radius, and grad r from the outline's angular change
    double r = r_true, ex = r_true > 0 ? dx / r_true : 0.0, ey = r_true > 0 ? dy / r_true : 0.0;
    double gxr = ex, gyr = ey;  // grad r
    if (!c.outline.round() && r_true > 0) {
      const double rc = c.outline.radius(ex, ey);
      const double rc2 = c.outline.radius(ex - kTurn * ey, ey + kTurn * ex);
      const double drc = (rc2 - rc) / kTurn;  // d rc / d psi
      r = r_true / rc;
      gxr = (ex + drc / rc * ey) / rc;
      gyr = (ey - drc / rc * ex) / rc;
      if (r >= c.round_reach_m) continue;
    }
    const double rr2 = r * r;
    double f, dfdr;
    if (r <= c.footprint_m) {
      const double R = c.sphere_radius_m;
      const double root = std::sqrt(std::max(R * R - rr2, 0.0));
      f = c.height_m - rr2 / (R + root);  // z(r) = sqrt(R^2 - r^2) - (R - h), without cancellation
      dfdr = root > r / kMaxFlankSlope ? -r / root : -kMaxFlankSlope;
    } else {
      f = c.rim_height_m - c.slope * (r - c.footprint_m);
      dfdr = -c.slope;
    }
    const double gx = dfdr * gxr, gy = dfdr * gyr;
    if (s.drop < 0) {
      s.cap_field_m = f;
      s.cap_dx = gx;
      s.cap_dy = gy;
    } else {
      // Polynomial smooth maximum; its partial derivatives are t and 1 - t.
      const double k = std::min(blend_dom, c.blend_m);
      const double t = k > 0 ? std::clamp(0.5 + 0.5 * (f - s.cap_field_m) / k, 0.0, 1.0)
                             : (f > s.cap_field_m ? 1.0 : 0.0);
      s.cap_field_m += t * (f - s.cap_field_m) + k * t * (1 - t);
      s.cap_dx += t * (gx - s.cap_dx);
      s.cap_dy += t * (gy - s.cap_dy);
    }
    if (f > field_dom) {
      field_dom = f;
      blend_dom = c.blend_m;
      s.drop = static_cast<int>(*it);
    }
  }
}

double HeightField::cap_height_m(double x_m, double y_m) const {
  return std::max(0.0, sample(x_m, y_m).cap_field_m);
}

std::vector<float> rasterise_water_height(const HeightField& field, const RasterSpec& raster) {
  std::vector<float> out(static_cast<std::size_t>(raster.width) * raster.height, 0.0f);
  tbb::parallel_for(tbb::blocked_range<int>(0, raster.height),
                    [&](const tbb::blocked_range<int>& rows) {
                      for (int j = rows.begin(); j != rows.end(); ++j) {
                        const double y = raster.y_of_row(j);
                        float* row = out.data() + static_cast<std::size_t>(j) * raster.width;
                        for (int i = 0; i < raster.width; ++i)
                          row[i] = static_cast<float>(field.water_height_m(raster.x_of_col(i), y));
                      }
                    });
  return out;
}

}  // namespace rivulet::field
