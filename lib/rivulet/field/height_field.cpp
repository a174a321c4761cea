// The water height field: spherical caps (DESIGN.md "Simulation model") smooth-unioned as the
// thesis's blobby shader merged drops (17.3), plus the surface grid's film (thesis 8).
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
  s.reach_m = s.footprint_m + (s.rim_height_m + s.blend_m) / s.slope;
  return s;
}

HeightField::HeightField(const std::vector<sim::Droplet>& drops, const sim::SurfaceGrid* grid,
                         HeightFieldOptions options)
    : drops_(&drops), grid_(grid), options_(options) {
  caps_.reserve(drops.size());
  std::vector<Disc> discs;
  discs.reserve(drops.size());
  for (const sim::Droplet& d : drops) {
    caps_.push_back(cap_shape(d, options_));
    discs.push_back({caps_.back().x_m, caps_.back().y_m, caps_.back().reach_m});
  }
  index_ = DropIndex(discs);
  if (grid_ && (grid_->cols <= 0 || grid_->rows <= 0 ||
                grid_->film_m.size() != static_cast<std::size_t>(grid_->cols) * grid_->rows))
    grid_ = nullptr;
}

FilmAxis film_axis(double coord_m, double cell_m, int n) {
  FilmAxis a;
  const double u = coord_m / cell_m - 0.5;
  if (n <= 1 || u <= 0) return a;
  if (u >= n - 1) {
    a.k0 = a.k1 = n - 1;
    return a;
  }
  a.k0 = static_cast<int>(u);
  a.k1 = a.k0 + 1;
  a.t = u - a.k0;
  a.dt = 1.0 / cell_m;
  return a;
}

void sample_film(const sim::SurfaceGrid& grid, const FilmAxis& ax, const FilmAxis& ay,
                 WaterSample& s) {
  const double* f = grid.film_m.data();
  const std::size_t r0 = static_cast<std::size_t>(ay.k0) * grid.cols;
  const std::size_t r1 = static_cast<std::size_t>(ay.k1) * grid.cols;
  const double f00 = f[r0 + ax.k0], f10 = f[r0 + ax.k1], f01 = f[r1 + ax.k0], f11 = f[r1 + ax.k1];
  const double bottom = f00 + (f10 - f00) * ax.t, top = f01 + (f11 - f01) * ax.t;
  s.film_m = bottom + (top - bottom) * ay.t;
  s.film_dx = ((f10 - f00) * (1 - ay.t) + (f11 - f01) * ay.t) * ax.dt;
  s.film_dy = (top - bottom) * ay.dt;
}

WaterSample HeightField::sample(double x_m, double y_m) const {
  WaterSample s;
  if (grid_)
    sample_film(*grid_, film_axis(x_m, grid_->cell_width_m(), grid_->cols),
                film_axis(y_m, grid_->cell_height_m(), grid_->rows), s);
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
    const double r = std::sqrt(r2);
    double f, dfdr;
    if (r <= c.footprint_m) {
      const double R = c.sphere_radius_m;
      const double root = std::sqrt(std::max(R * R - r2, 0.0));
      f = c.height_m - r2 / (R + root);  // z(r) = sqrt(R^2 - r^2) - (R - h), without cancellation
      dfdr = root > r / kMaxFlankSlope ? -r / root : -kMaxFlankSlope;
    } else {
      f = c.rim_height_m - c.slope * (r - c.footprint_m);
      dfdr = -c.slope;
    }
    const double gx = r > 0 ? dfdr * dx / r : 0.0, gy = r > 0 ? dfdr * dy / r : 0.0;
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
