// Motion blur by scattering each pixel along its path over the shutter. See motion_blur.h.
#include "rivulet/comp/image/motion_blur.h"

#include <algorithm>
#include <cmath>

namespace rivulet::comp {

namespace {

constexpr int kMaxSamples = 512;

// Adds `value * weight` to `out` at continuous pixel coordinate (u, v) (absolute; pixel x has
// its centre at x + 0.5), bilinearly.
void splat(io::Plate& out, double u, double v, const float* value, float weight) {
  const double fx = u - 0.5, fy = v - 0.5;
  const int x0 = static_cast<int>(std::floor(fx)), y0 = static_cast<int>(std::floor(fy));
  const float ax = static_cast<float>(fx - x0), ay = static_cast<float>(fy - y0);
  for (int dy = 0; dy < 2; ++dy) {
    for (int dx = 0; dx < 2; ++dx) {
      const int x = x0 + dx, y = y0 + dy;
      if (!contains(out.data_window, x, y)) continue;
      const float w = weight * (dx ? ax : 1 - ax) * (dy ? ay : 1 - ay);
      if (w == 0) continue;
      float* o = out.pixel(x, y);
      for (int k = 0; k < 4; ++k) o[k] += w * value[k];
    }
  }
}

}  // namespace

void motion_blur(io::Plate& image, const PlateMotion& motion, double shutter) {
  if (!(shutter > 0) || image.rgba.empty()) return;
  io::Plate out = blank_image(image.display_window, image.data_window);
  const io::PixelBox& win = image.data_window;
  const double half = shutter / 2;
  for (int y = win.min_y; y <= win.max_y; ++y) {
    for (int x = win.min_x; x <= win.max_x; ++x) {
      const float* value = image.pixel(x, y);
      if (value[0] == 0 && value[1] == 0 && value[2] == 0 && value[3] == 0) continue;
      const float* m = contains(motion.window, x, y) ? motion.at(x, y) : nullptr;
      // Path ends in pixel coordinates (y down): the vectors have v up.
      const double ax = m ? m[3] * half : 0, ay = m ? -m[4] * half : 0;
      const double bx = m ? m[0] * half : 0, by = m ? -m[1] * half : 0;
      const double length = std::hypot(bx - ax, by - ay);
      if (length < 1e-6) {
        float* o = out.pixel(x, y);
        for (int k = 0; k < 4; ++k) o[k] += value[k];
        continue;
      }
      const int n = std::clamp(static_cast<int>(std::ceil(length * 2)) + 1, 2, kMaxSamples);
      const float w = 1.0f / n;
      for (int s = 0; s < n; ++s) {
        const double t = (s + 0.5) / n;
        splat(out, x + 0.5 + ax + (bx - ax) * t, y + 0.5 + ay + (by - ay) * t, value, w);
      }
    }
  }
  image.rgba = std::move(out.rgba);
}

}  // namespace rivulet::comp
