// Frame-blended trails over pane-space water fields (thesis 13.5, Algorithms 8-9). See trails.h.
#include "rivulet/comp/trails.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>
#include <oneapi/tbb/parallel_for.h>

#include "rivulet/core/error.h"

namespace rivulet::comp {

namespace {

inline float clamp01(float v) {
  return std::isfinite(v) ? std::clamp(v, 0.0f, 1.0f) : 0.0f;
}
inline float finite_or_zero(float v) {
  return std::isfinite(v) ? v : 0.0f;
}

}  // namespace

WaterField blend_water(const std::vector<WaterPlanes>& history, const TrailOptions& options,
                       double pane_width_m, double pane_height_m) {
  if (history.empty()) throw ValueError("blend_water: no AOV frame given");
  const WaterPlanes& cur = history.back();
  for (const WaterPlanes& p : history) {
    if (p.width != cur.width || p.height != cur.height) {
      throw ValueError(fmt::format("AOV frames of different sizes ({}x{} and {}x{}) in one trail",
                                   p.width, p.height, cur.width, cur.height));
    }
  }
  if (!(options.alpha >= 0 && options.alpha <= 1)) {
    throw ValueError(fmt::format("--trail-alpha {} must be in [0, 1]", options.alpha));
  }
  const std::size_t first =
      history.size() - std::min<std::size_t>(history.size(), std::max(1, options.frames));
  const bool trails = options.frames > 1 && history.size() - first > 1 && options.alpha > 0;
  const float a = static_cast<float>(options.alpha);
  WaterField field(cur.width, cur.height, pane_width_m, pane_height_m);
  tbb::parallel_for(0, cur.height, [&](int j) {
    for (int i = 0; i < cur.width; ++i) {
      const std::size_t idx = static_cast<std::size_t>(j) * cur.width + i;
      WaterTexel& t = field.at(i, j);
      const float m = clamp01(cur.mask[idx]);
      t.wetness = cur.wetness ? clamp01(cur.wetness[idx]) : 0.0f;
      float tm = 0, th = 0, tx = 0, ty = 0, tz = 0;
      if (trails) {
        for (std::size_t f = first; f < history.size(); ++f) {
          const WaterPlanes& p = history[f];
          const float mf = clamp01(p.mask[idx]);
          tm = tm * (1 - a) + mf * a;
          th = th * (1 - a) + mf * finite_or_zero(p.thickness_m[idx]) * a;
          tx = tx * (1 - a) + mf * finite_or_zero(p.nx[idx]) * a;
          ty = ty * (1 - a) + mf * finite_or_zero(p.ny[idx]) * a;
          tz = tz * (1 - a) + mf * finite_or_zero(p.nz[idx]) * a;
        }
      }
      const float wc = m;
      const float wt = (1 - m) * tm;
      t.coverage = wc + wt;
      if (!(t.coverage > 0)) continue;
      // The trail's shape at full strength (its normal and thickness per unit coverage), laid
      // under the current drops by coverage.
      const float trail_h = tm > 0 ? th / tm : 0.0f;
      const float h = std::max(0.0f, finite_or_zero(cur.thickness_m[idx]));
      t.thickness_m = (wc * h + wt * trail_h) / t.coverage;
      float nx = wc * finite_or_zero(cur.nx[idx]) + (tm > 0 ? wt * tx / tm : 0.0f);
      float ny = wc * finite_or_zero(cur.ny[idx]) + (tm > 0 ? wt * ty / tm : 0.0f);
      float nz = wc * finite_or_zero(cur.nz[idx]) + (tm > 0 ? wt * tz / tm : 0.0f);
      const float len = std::sqrt(nx * nx + ny * ny + nz * nz);
      if (len > 1e-12f) {
        t.nx = nx / len;
        t.ny = ny / len;
        t.nz = nz / len;
      }
      t.trail = wt / t.coverage;
    }
  });
  return field;
}

}  // namespace rivulet::comp
