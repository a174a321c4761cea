// Mip pyramid of the working plate (box 2x2 reduction, trilinear lookups). See mip_pyramid.h.
#include "rivulet/comp/image/mip_pyramid.h"

#include <cmath>

#include <oneapi/tbb/parallel_for.h>

namespace rivulet::comp {

namespace {

// Level-space lookup: the texel (x, y) of a width x height buffer at `origin`, zero outside.
inline const float* texel(const float* rgba, int width, int height, int x, int y) {
  static const float kZero[4] = {0, 0, 0, 0};
  if (x < 0 || y < 0 || x >= width || y >= height) return kZero;
  return rgba + (static_cast<std::size_t>(y) * width + x) * 4;
}

inline Rgba bilerp(const float* rgba, int width, int height, double fx, double fy) {
  const double flx = std::floor(fx), fly = std::floor(fy);
  const int x = static_cast<int>(flx), y = static_cast<int>(fly);
  const float tx = static_cast<float>(fx - flx), ty = static_cast<float>(fy - fly);
  const float* a = texel(rgba, width, height, x, y);
  const float* b = texel(rgba, width, height, x + 1, y);
  const float* c = texel(rgba, width, height, x, y + 1);
  const float* d = texel(rgba, width, height, x + 1, y + 1);
  Rgba out;
  for (int k = 0; k < 4; ++k) {
    const float top = a[k] + (b[k] - a[k]) * tx;
    const float bottom = c[k] + (d[k] - c[k]) * tx;
    out[k] = top + (bottom - top) * ty;
  }
  return out;
}

}  // namespace

MipPyramid::MipPyramid(const io::Plate& image, int max_levels) : base_(image) {
  const float* src = image.rgba.data();
  int sw = box_width(image.data_window), sh = box_height(image.data_window);
  if (image.data_window.empty()) return;
  // Level l covers level-0 pixels from the data origin rounded down to a multiple of 2^l, so that
  // a level-l texel holds the 2^l x 2^l block of level-0 pixels it lies over.
  int ox = image.data_window.min_x, oy = image.data_window.min_y;
  for (int l = 1; l <= max_levels && (sw > 1 || sh > 1); ++l) {
    const int prev_ox = ox, prev_oy = oy;
    const int nx0 = static_cast<int>(std::floor(prev_ox / 2.0));
    const int ny0 = static_cast<int>(std::floor(prev_oy / 2.0));
    const int nx1 = static_cast<int>(std::floor((prev_ox + sw - 1) / 2.0));
    const int ny1 = static_cast<int>(std::floor((prev_oy + sh - 1) / 2.0));
    Level level;
    level.min_x = nx0;
    level.min_y = ny0;
    level.width = nx1 - nx0 + 1;
    level.height = ny1 - ny0 + 1;
    level.rgba.assign(static_cast<std::size_t>(level.width) * level.height * 4, 0.0f);
    tbb::parallel_for(0, level.height, [&](int j) {
      for (int i = 0; i < level.width; ++i) {
        const int sx = 2 * (nx0 + i) - prev_ox, sy = 2 * (ny0 + j) - prev_oy;
        float* o = level.rgba.data() + (static_cast<std::size_t>(j) * level.width + i) * 4;
        for (int dy = 0; dy < 2; ++dy) {
          for (int dx = 0; dx < 2; ++dx) {
            const float* t = texel(src, sw, sh, sx + dx, sy + dy);
            for (int k = 0; k < 4; ++k) o[k] += 0.25f * t[k];
          }
        }
      }
    });
    levels_.push_back(std::move(level));
    const Level& made = levels_.back();
    src = made.rgba.data();
    sw = made.width;
    sh = made.height;
    ox = made.min_x;
    oy = made.min_y;
  }
}

Rgba MipPyramid::sample_level(int level, double u, double v) const {
  if (level == 0) {
    return bilerp(base_.rgba.data(), box_width(base_.data_window), box_height(base_.data_window),
                  u - 0.5 - base_.data_window.min_x, v - 0.5 - base_.data_window.min_y);
  }
  const Level& l = levels_[static_cast<std::size_t>(level - 1)];
  const double scale = std::ldexp(1.0, -level);
  return bilerp(l.rgba.data(), l.width, l.height, u * scale - 0.5 - l.min_x,
                v * scale - 0.5 - l.min_y);
}

Rgba MipPyramid::filtered(double u, double v, double width_px) const {
  if (!(width_px > 1.0) || levels_.empty()) return sample_level(0, u, v);
  const double lod = std::min(std::log2(width_px), static_cast<double>(levels() - 1));
  const int l0 = static_cast<int>(std::floor(lod));
  const float t = static_cast<float>(lod - l0);
  const Rgba a = sample_level(l0, u, v);
  if (l0 + 1 >= levels() || t == 0.0f) return a;
  const Rgba b = sample_level(l0 + 1, u, v);
  Rgba out;
  for (int k = 0; k < 4; ++k) out[k] = a[k] + (b[k] - a[k]) * t;
  return out;
}

}  // namespace rivulet::comp
