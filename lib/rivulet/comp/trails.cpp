// Frame-blended trails over pane-space water fields (thesis 13.5, Algorithms 8-9). See trails.h.
#include "rivulet/comp/trails.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>
#include <oneapi/tbb/parallel_for.h>

#include "rivulet/core/error.h"

namespace rivulet::comp {

namespace {

using C = field::AovChannel;

// A film steeper than this (about 84 degrees) is read as this steep.
constexpr float kMinFilmNormalZ = 0.1f;

inline float clamp01(float v) {
  return std::isfinite(v) ? std::clamp(v, 0.0f, 1.0f) : 0.0f;
}
inline float finite_or_zero(float v) {
  return std::isfinite(v) ? v : 0.0f;
}

void require_planes(const field::AovFrame& f, const field::AovFrame& size_of, const char* what) {
  const std::size_t n = static_cast<std::size_t>(size_of.width) * size_of.height;
  if (f.width != size_of.width || f.height != size_of.height) {
    throw ValueError(fmt::format("AOV frames of different sizes ({}x{} and {}x{}) in one trail",
                                 f.width, f.height, size_of.width, size_of.height));
  }
  for (C c : {C::Mask, C::Thickness, C::NormalX, C::NormalY, C::NormalZ}) {
    if (f.plane(c).size() != n) {
      throw ValueError(fmt::format("{} AOV frame lacks channel {}", what,
                                   field::kAovChannelNames[static_cast<std::size_t>(c)]));
    }
  }
}

}  // namespace

WaterField blend_water(field::AovFrame&& current,
                       const std::vector<const field::AovFrame*>& earlier,
                       const TrailOptions& options, double pane_width_m, double pane_height_m) {
  require_planes(current, current, "the current");
  for (const field::AovFrame* f : earlier) require_planes(*f, current, "an earlier");
  if (!(options.alpha >= 0 && options.alpha <= 1)) {
    throw ValueError(fmt::format("--trail-alpha {} must be in [0, 1]", options.alpha));
  }
  const std::size_t keep = std::min<std::size_t>(
      earlier.size(), static_cast<std::size_t>(std::max(1, options.frames) - 1));
  const std::vector<const field::AovFrame*> history(earlier.end() - static_cast<long>(keep),
                                                    earlier.end());
  const bool trails = !history.empty() && options.alpha > 0;
  const float a = static_cast<float>(options.alpha);
  const int w = current.width, h = current.height;
  WaterField field = WaterField::empty(w, h, pane_width_m, pane_height_m);
  field.coverage = std::move(current.plane(C::Mask));
  field.thickness_m = std::move(current.plane(C::Thickness));
  field.nx = std::move(current.plane(C::NormalX));
  field.ny = std::move(current.plane(C::NormalY));
  field.nz = std::move(current.plane(C::NormalZ));
  if (current.plane(C::Wetness).size() == field.coverage.size()) {
    field.wetness = std::move(current.plane(C::Wetness));
  }
  // The film's slope comes from the current frame's normals where no drop covers it, before the
  // blend lays older water over them: the film is what is on the glass now, not an echo.
  const bool film =
      std::any_of(field.wetness.begin(), field.wetness.end(), [](float v) { return v > 0; });
  if (film) {
    field.film_gx.assign(field.coverage.size(), 0.0f);
    field.film_gy.assign(field.coverage.size(), 0.0f);
  }
  if (trails) field.trail.assign(field.coverage.size(), 0.0f);
  tbb::parallel_for(0, h, [&](int j) {
    for (int i = 0; i < w; ++i) {
      const std::size_t k = static_cast<std::size_t>(j) * w + i;
      if (!field.wetness.empty()) field.wetness[k] = clamp01(field.wetness[k]);
      const float m = clamp01(field.coverage[k]);
      const float h_cur = std::max(0.0f, finite_or_zero(field.thickness_m[k]));
      const float cx = finite_or_zero(field.nx[k]), cy = finite_or_zero(field.ny[k]),
                  cz = finite_or_zero(field.nz[k]);
      if (film && !(m > 0) && field.wetness[k] > 0) {
        // N = normalize(-dh/dx, -dh/dy, +-1) (docs/aov-spec.md), so dh/dx = -N.x / |N.z|.
        const float inv_nz = 1.0f / std::max(kMinFilmNormalZ, std::abs(cz));
        field.film_gx[k] = -cx * inv_nz;
        field.film_gy[k] = -cy * inv_nz;
      }
      float tm = 0, th = 0, tx = 0, ty = 0, tz = 0;
      if (trails) {
        auto blend = [&](float mf, float hf, float nxf, float nyf, float nzf) {
          tm = tm * (1 - a) + mf * a;
          th = th * (1 - a) + mf * hf * a;
          tx = tx * (1 - a) + mf * nxf * a;
          ty = ty * (1 - a) + mf * nyf * a;
          tz = tz * (1 - a) + mf * nzf * a;
        };
        for (const field::AovFrame* f : history) {
          blend(clamp01(f->plane(C::Mask)[k]), finite_or_zero(f->plane(C::Thickness)[k]),
                finite_or_zero(f->plane(C::NormalX)[k]), finite_or_zero(f->plane(C::NormalY)[k]),
                finite_or_zero(f->plane(C::NormalZ)[k]));
        }
        blend(m, h_cur, cx, cy, cz);
      }
      const float wc = m, wt = (1 - m) * tm;
      const float coverage = wc + wt;
      field.coverage[k] = coverage;
      if (!(coverage > 0)) {
        field.thickness_m[k] = 0;
        continue;
      }
      // The trail's shape at full strength (its normal and thickness per unit coverage), laid
      // under the current drops by coverage.
      const float trail_h = tm > 0 ? th / tm : 0.0f;
      field.thickness_m[k] = (wc * h_cur + wt * trail_h) / coverage;
      const float nx = wc * cx + (tm > 0 ? wt * tx / tm : 0.0f);
      const float ny = wc * cy + (tm > 0 ? wt * ty / tm : 0.0f);
      const float nz = wc * cz + (tm > 0 ? wt * tz / tm : 0.0f);
      const float len = std::sqrt(nx * nx + ny * ny + nz * nz);
      if (len > 1e-12f) {
        field.nx[k] = nx / len;
        field.ny[k] = ny / len;
        field.nz[k] = nz / len;
      }
      if (trails) field.trail[k] = wt / coverage;
    }
  });
  return field;
}

}  // namespace rivulet::comp
