// Pane-space water planes and their bilinear lookup. See water_field.h.
#include "rivulet/comp/water_field.h"

#include <cmath>

namespace rivulet::comp {

WaterField::WaterField(int width, int height, double pane_width_m, double pane_height_m)
    : WaterField(empty(width, height, pane_width_m, pane_height_m)) {
  const std::size_t n = static_cast<std::size_t>(width) * height;
  coverage.assign(n, 0.0f);
  thickness_m.assign(n, 0.0f);
  nx.assign(n, 0.0f);
  ny.assign(n, 0.0f);
  nz.assign(n, 1.0f);
  wetness.assign(n, 0.0f);
  film_gx.assign(n, 0.0f);
  film_gy.assign(n, 0.0f);
  trail.assign(n, 0.0f);
}

WaterField WaterField::empty(int width, int height, double pane_width_m, double pane_height_m) {
  WaterField f;
  f.width_ = width;
  f.height_ = height;
  f.pane_width_m_ = pane_width_m;
  f.pane_height_m_ = pane_height_m;
  return f;
}

WaterTexel WaterField::at(int i, int j) const {
  const std::size_t k = index(i, j);
  WaterTexel t;
  t.coverage = coverage[k];
  t.thickness_m = thickness_m[k];
  t.nx = nx[k];
  t.ny = ny[k];
  t.nz = nz[k];
  t.wetness = wetness.empty() ? 0.0f : wetness[k];
  t.film_gx = film_gx.empty() ? 0.0f : film_gx[k];
  t.film_gy = film_gy.empty() ? 0.0f : film_gy[k];
  t.trail = trail.empty() ? 0.0f : trail[k];
  return t;
}

void WaterField::set(int i, int j, const WaterTexel& t) {
  const std::size_t k = index(i, j);
  coverage[k] = t.coverage;
  thickness_m[k] = t.thickness_m;
  nx[k] = t.nx;
  ny[k] = t.ny;
  nz[k] = t.nz;
  if (!wetness.empty()) wetness[k] = t.wetness;
  if (!film_gx.empty()) film_gx[k] = t.film_gx;
  if (!film_gy.empty()) film_gy[k] = t.film_gy;
  if (!trail.empty()) trail[k] = t.trail;
}

WaterTexel WaterField::sample(double x_m, double y_m) const {
  const double fx = x_m / pane_width_m_ * width_ - 0.5;
  const double fy = (pane_height_m_ - y_m) / pane_height_m_ * height_ - 0.5;
  const double flx = std::floor(fx), fly = std::floor(fy);
  const int x = static_cast<int>(flx), y = static_cast<int>(fly);
  const float tx = static_cast<float>(fx - flx), ty = static_cast<float>(fy - fly);
  const float w[4] = {(1 - tx) * (1 - ty), tx * (1 - ty), (1 - tx) * ty, tx * ty};
  const int xs[4] = {x, x + 1, x, x + 1}, ys[4] = {y, y, y + 1, y + 1};
  WaterTexel out;
  out.nz = 0;
  float water_w = 0;
  const bool has_wet = !wetness.empty(), has_trail = !trail.empty();
  const bool has_slope = !film_gx.empty();
  for (int k = 0; k < 4; ++k) {
    if (xs[k] < 0 || ys[k] < 0 || xs[k] >= width_ || ys[k] >= height_) continue;
    const std::size_t i = index(xs[k], ys[k]);
    const float c = coverage[i];
    out.coverage += w[k] * c;
    if (has_wet && wetness[i] > 0) {
      out.wetness += w[k] * wetness[i];
      if (has_slope) {  // the slope is 0 where the glass is dry
        out.film_gx += w[k] * film_gx[i];
        out.film_gy += w[k] * film_gy[i];
      }
    }
    if (c > 0) {
      const float ww = w[k] * c;
      water_w += ww;
      out.thickness_m += ww * thickness_m[i];
      out.nx += ww * nx[i];
      out.ny += ww * ny[i];
      out.nz += ww * nz[i];
      if (has_trail) out.trail += ww * trail[i];
    }
  }
  if (water_w > 0) {
    out.thickness_m /= water_w;
    out.trail /= water_w;
    const float len = std::sqrt(out.nx * out.nx + out.ny * out.ny + out.nz * out.nz);
    if (len > 0) {
      out.nx /= len;
      out.ny /= len;
      out.nz /= len;
      return out;
    }
  }
  out.nx = out.ny = 0;
  out.nz = 1;
  return out;
}

}  // namespace rivulet::comp
