// Holdout mattes over the comp. See holdout.h.
#include "rivulet/comp/holdout.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>
#include <oneapi/tbb/parallel_for.h>

#include "rivulet/comp/image/pixel_boxes.h"
#include "rivulet/core/error.h"

namespace rivulet::comp {

namespace {

// Calls f(x, y, m) for every pixel of `window` (rows in parallel) with its matte value m > 0.
template <class F>
void for_held_pixels(const io::PixelBox& window, const HoldoutMatte& matte, F&& f) {
  const io::PixelBox box = intersected(window, matte.display);
  if (box.empty()) return;
  tbb::parallel_for(box.min_y, box.max_y + 1, [&](int y) {
    for (int x = box.min_x; x <= box.max_x; ++x) {
      const float m = matte.at(x, y);
      if (m > 0) f(x, y, m);
    }
  });
}

}  // namespace

HoldoutMatte holdout_matte(const io::Plate& image, const io::PixelBox& plate_display) {
  if (image.display_window != plate_display) {
    throw ValueError(fmt::format(
        "holdout '{}': its display window {} differs from the plate's {} (a matte must have "
        "the plate's format)",
        image.path, io::to_string(image.display_window), io::to_string(plate_display)));
  }
  HoldoutMatte matte;
  matte.display = plate_display;
  matte.values.assign(static_cast<std::size_t>(plate_display.width()) * plate_display.height(),
                      0.0f);
  const io::PixelBox box = intersected(image.data_window, plate_display);
  const int channel = image.has_alpha ? 3 : 0;
  for (int y = box.min_y; y <= box.max_y; ++y) {
    for (int x = box.min_x; x <= box.max_x; ++x) {
      const float v = image.pixel(x, y)[channel];
      matte.values[static_cast<std::size_t>(y - plate_display.min_y) * plate_display.width() +
                   (x - plate_display.min_x)] = std::isnan(v) ? 0.0f : std::clamp(v, 0.0f, 1.0f);
    }
  }
  return matte;
}

void apply_holdout(CompResult& result, const io::Plate& plate, const HoldoutMatte& matte,
                   std::vector<std::pair<std::vector<float>*, int>> extra_layers) {
  static const float kZero[4] = {0, 0, 0, 0};
  const io::PixelBox& win = result.beauty.data_window;
  const io::PixelBox& disp = result.beauty.display_window;
  const std::size_t row = static_cast<std::size_t>(win.width());
  for_held_pixels(win, matte, [&](int x, int y, float m) {
    const float* p = contains(plate.data_window, x, y) ? plate.pixel(x, y) : kZero;
    float* b = result.beauty.pixel(x, y);
    for (int k = 0; k < 4; ++k) b[k] = b[k] * (1 - m) + p[k] * m;
    for (io::Plate* layer : {&result.drops, &result.trails}) {
      if (layer->rgba.empty()) continue;
      float* d = layer->pixel(x, y);
      for (int k = 0; k < 4; ++k) d[k] *= 1 - m;
    }
    const std::size_t i = static_cast<std::size_t>(y - win.min_y) * row + (x - win.min_x);
    if (!result.stmap.empty()) {
      float* st = result.stmap.data() + i * 2;
      const float s = (x - disp.min_x + 0.5f) / static_cast<float>(disp.width());
      const float t = 1.0f - (y - disp.min_y + 0.5f) / static_cast<float>(disp.height());
      st[0] = st[0] * (1 - m) + s * m;
      st[1] = st[1] * (1 - m) + t * m;
    }
    for (auto& [plane, channels] : extra_layers) {
      float* v = plane->data() + i * static_cast<std::size_t>(channels);
      for (int k = 0; k < channels; ++k) v[k] *= 1 - m;
    }
  });
}

void restore_held_plate(io::Plate& beauty, const io::Plate& plate, const HoldoutMatte& matte) {
  static const float kZero[4] = {0, 0, 0, 0};
  for_held_pixels(beauty.data_window, matte, [&](int x, int y, float m) {
    if (m < 1.0f) return;
    const float* p = contains(plate.data_window, x, y) ? plate.pixel(x, y) : kZero;
    std::copy(p, p + 4, beauty.pixel(x, y));
  });
}

}  // namespace rivulet::comp
