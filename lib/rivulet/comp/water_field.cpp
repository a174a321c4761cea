// Pane-space water texels and their bilinear lookup. See water_field.h.
#include "rivulet/comp/water_field.h"

#include <cmath>

namespace rivulet::comp {

namespace {

inline bool texel_wet(const WaterTexel& t) {
  return t.coverage > 0 || t.wetness > 0;
}

}  // namespace

bool WaterField::dry_at(double x_m, double y_m) const {
  const double fx = x_m / pane_width_m_ * width_ - 0.5;
  const double fy = (pane_height_m_ - y_m) / pane_height_m_ * height_ - 0.5;
  const int x = static_cast<int>(std::floor(fx)), y = static_cast<int>(std::floor(fy));
  for (int j = y; j <= y + 1; ++j) {
    if (j < 0 || j >= height_) continue;
    for (int i = x; i <= x + 1; ++i) {
      if (i >= 0 && i < width_ && texel_wet(at(i, j))) return false;
    }
  }
  return true;
}

bool WaterField::all_dry() const {
  for (const WaterTexel& t : texels_) {
    if (texel_wet(t)) return false;
  }
  return true;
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
  for (int k = 0; k < 4; ++k) {
    if (xs[k] < 0 || ys[k] < 0 || xs[k] >= width_ || ys[k] >= height_) continue;
    const WaterTexel& t = at(xs[k], ys[k]);
    out.coverage += w[k] * t.coverage;
    out.wetness += w[k] * t.wetness;
    if (t.coverage > 0 || t.thickness_m > 0) {
      const float ww = w[k] * t.coverage;
      water_w += ww;
      out.thickness_m += ww * t.thickness_m;
      out.nx += ww * t.nx;
      out.ny += ww * t.ny;
      out.nz += ww * t.nz;
      out.trail += ww * t.trail;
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
    }
  }
  if (!(water_w > 0) || !(out.nx * out.nx + out.ny * out.ny + out.nz * out.nz > 0)) {
    out.nx = out.ny = 0;
    out.nz = 1;
  }
  return out;
}

}  // namespace rivulet::comp
