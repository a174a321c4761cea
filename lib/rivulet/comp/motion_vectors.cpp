// AOV motion vectors mapped into plate pixels. See motion_vectors.h.
#include "rivulet/comp/motion_vectors.h"

#include <algorithm>
#include <cmath>

#include <oneapi/tbb/parallel_for.h>

namespace rivulet::comp {

namespace {

// Where pane point `pane` appears on the plate (pixel coordinates from the display's corner).
Vec2 on_plate(const PaneGeometry& geometry, const Homography* pin, const Vec2& pane) {
  const Vec2 p = geometry.pane_to_pixel(pane.x, pane.y);
  return pin ? pin->apply(p) : p;
}

}  // namespace

float PaneMotion::max_abs_px() const {
  float m = 0;
  for (const auto* plane : {&forward_u, &forward_v, &backward_u, &backward_v}) {
    for (float v : *plane) {
      if (std::isfinite(v)) m = std::max(m, std::abs(v));
    }
  }
  return m;
}

PlateMotion plate_motion(const PaneMotion& motion, const PaneGeometry& geometry,
                         const io::PixelBox& display, const io::PixelBox& window,
                         const Homography* pin) {
  PlateMotion out;
  out.window = window;
  if (window.empty()) return out;
  out.vectors.assign(
      static_cast<std::size_t>(window.width()) * window.height() * PlateMotion::kFloats, 0.0f);
  if (motion.width <= 0 || motion.height <= 0) return out;
  const Homography to_virtual = pin ? pin->inverse() : Homography();
  const double texel_w = motion.pane_width_m / motion.width;
  const double texel_h = motion.pane_height_m / motion.height;
  tbb::parallel_for(window.min_y, window.max_y + 1, [&](int y) {
    for (int x = window.min_x; x <= window.max_x; ++x) {
      const Vec2 p(x - display.min_x + 0.5, y - display.min_y + 0.5);
      const Vec2 v = pin ? to_virtual.apply(p) : p;
      const Vec2 pane = geometry.pixel_to_pane(v.x, v.y);
      const long i = static_cast<long>(std::floor(pane.x / texel_w));
      const long j = static_cast<long>(std::floor((motion.pane_height_m - pane.y) / texel_h));
      if (i < 0 || j < 0 || i >= motion.width || j >= motion.height) continue;
      const std::size_t k = static_cast<std::size_t>(j) * motion.width + i;
      float* o = const_cast<float*>(out.at(x, y));
      const float a = k < motion.coverage.size() ? motion.coverage[k] : 0.0f;
      o[2] = o[5] = std::isfinite(a) ? std::clamp(a, 0.0f, 1.0f) : 0.0f;
      const Vec2 here = on_plate(geometry, pin, pane);
      const float uv[2][2] = {{motion.forward_u[k], motion.forward_v[k]},
                              {motion.backward_u[k], motion.backward_v[k]}};
      for (int d = 0; d < 2; ++d) {
        if (!(std::isfinite(uv[d][0]) && std::isfinite(uv[d][1])) ||
            (uv[d][0] == 0 && uv[d][1] == 0)) {
          continue;
        }
        const Vec2 moved(pane.x + uv[d][0] * texel_w, pane.y + uv[d][1] * texel_h);
        const Vec2 there = on_plate(geometry, pin, moved);
        o[d * 3] = static_cast<float>(there.x - here.x);
        o[d * 3 + 1] = static_cast<float>(here.y - there.y);  // v up
      }
    }
  });
  return out;
}

}  // namespace rivulet::comp
