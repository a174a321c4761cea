// Rasterising the droplet state into AOV planes (DESIGN.md "Per-frame outputs"; the Dmass map of
// thesis 10.2 / Algorithm 7; the merging look of 17.3 comes from the HeightField).
#include "rivulet/field/aov_frame.h"

#include <algorithm>
#include <cmath>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

namespace rivulet::field {

void AovFrame::resize(int w, int h) {
  width = w;
  height = h;
  for (auto& p : planes) p.assign(static_cast<std::size_t>(w) * h, 0.0f);
}

namespace {

double smoothstep01(double t) {
  t = std::clamp(t, 0.0, 1.0);
  return t * t * (3 - 2 * t);
}

}  // namespace

AovFrame rasterise_aovs(const HeightField& field, const sim::SurfaceGrid* grid,
                        const RasterSpec& raster, const AovOptions& options) {
  AovFrame frame;
  frame.resize(raster.width, raster.height);
  const double side = options.face == DropsFace::Near ? 1.0 : -1.0;
  const double edge_m =
      options.mask_edge_px * std::sqrt(raster.pixel_width_m() * raster.pixel_height_m());
  const double to_px_u = raster.width / raster.pane_width_m / options.fps;
  const double to_px_v = raster.height / raster.pane_height_m / options.fps;
  const bool have_grid = grid && grid->cols > 0 && grid->rows > 0 &&
                         grid->affinity.size() == static_cast<std::size_t>(grid->cols) * grid->rows;
  const auto& drops = field.drops();

  tbb::parallel_for(
      tbb::blocked_range<int>(0, raster.height), [&](const tbb::blocked_range<int>& rows) {
        for (int j = rows.begin(); j != rows.end(); ++j) {
          const double y = raster.y_of_row(j);
          const int grid_row = have_grid ? grid->row_of(y) : 0;
          const std::size_t base = static_cast<std::size_t>(j) * raster.width;
          for (int i = 0; i < raster.width; ++i) {
            const double x = raster.x_of_col(i);
            const WaterSample s = field.sample(x, y);
            const std::size_t p = base + i;
            const auto put = [&](AovChannel c, double v) {
              frame.plane(c)[p] = static_cast<float>(v);
            };

            put(AovChannel::Thickness, s.height_m());
            if (s.cap_field_m > 0) {
              const double grad = std::hypot(s.cap_dx, s.cap_dy);
              // Distance inside the rim, to first order: field / |gradient|.
              const double inside_m = grad > 0 ? s.cap_field_m / grad : HUGE_VAL;
              put(AovChannel::Mask, edge_m > 0 ? smoothstep01(inside_m / edge_m) : 1.0);
              const sim::Droplet& d = drops[static_cast<std::size_t>(s.drop)];
              put(AovChannel::Mass, options.water_density_kg_m3 * d.volume_m3);
              put(AovChannel::ForwardU, d.vx_m_s * to_px_u);
              put(AovChannel::ForwardV, d.vy_m_s * to_px_v);
            }
            const double gx = s.height_dx(), gy = s.height_dy();
            const double n = std::sqrt(gx * gx + gy * gy + 1.0);
            put(AovChannel::NormalX, -gx / n);
            put(AovChannel::NormalY, -gy / n);
            put(AovChannel::NormalZ, side / n);
            put(AovChannel::Wetness,
                options.wetness_reference_m > 0
                    ? std::clamp(s.film_m / options.wetness_reference_m, 0.0, 1.0)
                    : (s.film_m > 0 ? 1.0 : 0.0));
            put(AovChannel::Affinity,
                have_grid ? grid->affinity[grid->index(grid->col_of(x), grid_row)] : 1.0);
          }
        }
      });
  return frame;
}

}  // namespace rivulet::field
