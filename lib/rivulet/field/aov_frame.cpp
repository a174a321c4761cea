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
  rasterise_aovs(field, grid, raster, options, frame);
  return frame;
}

void rasterise_aovs(const HeightField& field, const sim::SurfaceGrid* grid,
                    const RasterSpec& raster, const AovOptions& options, AovFrame& frame) {
  const int width = raster.width;
  frame.width = width;
  frame.height = raster.height;
  for (auto& p : frame.planes) p.resize(static_cast<std::size_t>(width) * raster.height);
  const double side = options.face == sim::DropsSide::Near ? 1.0 : -1.0;
  const double edge_m =
      options.mask_edge_px * std::sqrt(raster.pixel_width_m() * raster.pixel_height_m());
  const double inv_edge = edge_m > 0 ? 1.0 / edge_m : HUGE_VAL;
  const double to_px_u = width / raster.pane_width_m / options.fps;
  const double to_px_v = raster.height / raster.pane_height_m / options.fps;
  const double inv_wet_ref =
      options.wetness_reference_m > 0 ? 1.0 / options.wetness_reference_m : HUGE_VAL;
  const bool have_affinity =
      grid && grid->cols > 0 && grid->rows > 0 &&
      grid->affinity.size() == static_cast<std::size_t>(grid->cols) * grid->rows;
  const auto& drops = field.drops();

  // Per column (the same for every row): x and the affinity column.
  std::vector<double> xs(width);
  std::vector<int> affinity_col(have_affinity ? width : 0);
  for (int i = 0; i < width; ++i) {
    xs[i] = raster.x_of_col(i);
    if (have_affinity) affinity_col[i] = grid->col_of(xs[i]);
  }

  tbb::parallel_for(
      tbb::blocked_range<int>(0, raster.height), [&](const tbb::blocked_range<int>& rows) {
        for (int j = rows.begin(); j != rows.end(); ++j) {
          const double y = raster.y_of_row(j);
          const double* affinity_row =
              have_affinity ? grid->affinity.data() + grid->index(0, grid->row_of(y)) : nullptr;
          const std::size_t base = static_cast<std::size_t>(j) * width;
          float* out[kAovChannelCount];
          for (std::size_t c = 0; c < kAovChannelCount; ++c) out[c] = frame.planes[c].data() + base;
          const auto put = [&](AovChannel c, int i, double v) {
            out[static_cast<std::size_t>(c)][i] = static_cast<float>(v);
          };
          for (int i = 0; i < width; ++i) {
            WaterSample s;
            field.sample_film(xs[i], y, s);
            field.sample_caps(xs[i], y, s);

            put(AovChannel::Thickness, i, s.height_m());
            if (s.cap_field_m > 0) {
              const double grad2 = s.cap_dx * s.cap_dx + s.cap_dy * s.cap_dy;
              // Distance inside the rim, to first order: field / |gradient|.
              const double inside =
                  grad2 > 0 ? s.cap_field_m / std::sqrt(grad2) * inv_edge : HUGE_VAL;
              put(AovChannel::Mask, i, smoothstep01(inside));
              const sim::Droplet& d = drops[static_cast<std::size_t>(s.drop)];
              put(AovChannel::Mass, i, options.water_density_kg_m3 * d.volume_m3);
              put(AovChannel::DropId, i, static_cast<double>(d.id));
              put(AovChannel::ForwardU, i, d.vx_m_s * to_px_u);
              put(AovChannel::ForwardV, i, d.vy_m_s * to_px_v);
              put(AovChannel::BackwardU, i, -d.vx_m_s * to_px_u);
              put(AovChannel::BackwardV, i, -d.vy_m_s * to_px_v);
            } else {
              put(AovChannel::Mask, i, 0);
              put(AovChannel::Mass, i, 0);
              put(AovChannel::DropId, i, 0);
              put(AovChannel::ForwardU, i, 0);
              put(AovChannel::ForwardV, i, 0);
              put(AovChannel::BackwardU, i, 0);
              put(AovChannel::BackwardV, i, 0);
            }
            const double gx = s.height_dx(), gy = s.height_dy();
            const double inv_n = 1.0 / std::sqrt(gx * gx + gy * gy + 1.0);
            put(AovChannel::NormalX, i, -gx * inv_n);
            put(AovChannel::NormalY, i, -gy * inv_n);
            put(AovChannel::NormalZ, i, side * inv_n);
            put(AovChannel::Wetness, i,
                inv_wet_ref < HUGE_VAL ? std::clamp(s.film_m * inv_wet_ref, 0.0, 1.0)
                                       : (s.film_m > 0 ? 1.0 : 0.0));
            put(AovChannel::Affinity, i, affinity_row ? affinity_row[affinity_col[i]] : 1.0);
          }
        }
      });
}

}  // namespace rivulet::field
