// Lat-long environment lookups for reflections. See environment_map.h.
#include "rivulet/comp/environment_map.h"

#include <algorithm>
#include <cmath>

namespace rivulet::comp {

EnvironmentMap::EnvironmentMap(const std::array<float, 3>& rgb) : rgb_(rgb) {}

EnvironmentMap::EnvironmentMap(const io::Plate& image)
    : width_(static_cast<int>(image.data_window.width())),
      height_(static_cast<int>(image.data_window.height())) {
  pixels_.resize(static_cast<std::size_t>(width_) * height_ * 3);
  for (std::size_t i = 0; i < static_cast<std::size_t>(width_) * height_; ++i) {
    for (int k = 0; k < 3; ++k) pixels_[i * 3 + k] = image.rgba[i * 4 + k];
  }
  if (pixels_.empty()) rgb_ = {0, 0, 0};
}

std::array<float, 3> EnvironmentMap::lookup(const Vec3& d) const {
  if (pixels_.empty()) return rgb_;
  const double len = d.length();
  if (!(len > 0)) return rgb_;
  const double y = std::clamp(d.y / len, -1.0, 1.0);
  const double u = 0.5 + std::atan2(d.x, -d.z) / (2 * M_PI);  // 0.5: straight ahead
  const double v = std::acos(y) / M_PI;                       // 0: straight up
  const double fx = u * width_ - 0.5, fy = std::clamp(v * height_ - 0.5, 0.0, height_ - 1.0);
  const double flx = std::floor(fx), fly = std::floor(fy);
  const double tx = fx - flx, ty = fy - fly;
  const int x0 = ((static_cast<int>(flx) % width_) + width_) % width_, x1 = (x0 + 1) % width_;
  const int y0 = static_cast<int>(fly), y1 = std::min(y0 + 1, height_ - 1);
  std::array<float, 3> out{0, 0, 0};
  auto at = [&](int x, int yy, int k) {
    return pixels_[(static_cast<std::size_t>(yy) * width_ + x) * 3 + k];
  };
  for (int k = 0; k < 3; ++k) {
    const double top = at(x0, y0, k) * (1 - tx) + at(x1, y0, k) * tx;
    const double bottom = at(x0, y1, k) * (1 - tx) + at(x1, y1, k) * tx;
    out[static_cast<std::size_t>(k)] = static_cast<float>(top * (1 - ty) + bottom * ty);
  }
  return out;
}

}  // namespace rivulet::comp
