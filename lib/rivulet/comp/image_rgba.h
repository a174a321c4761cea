/// @file image_rgba.h
/// @brief The compositor's working image: interleaved float RGBA over a data window, placed in a
/// display window (OpenEXR's two windows, inclusive pixel boxes in absolute pixel coordinates).
/// Pixels outside the data window are black and transparent.
#pragma once

#include <algorithm>
#include <cstddef>
#include <vector>

namespace rivulet::comp {

/// An inclusive pixel box, as OpenEXR's Box2i.
struct PixelWindow {
  int x0 = 0, y0 = 0, x1 = -1, y1 = -1;

  int width() const { return x1 - x0 + 1; }
  int height() const { return y1 - y0 + 1; }
  bool empty() const { return x1 < x0 || y1 < y0; }
  bool contains(int x, int y) const { return x >= x0 && x <= x1 && y >= y0 && y <= y1; }
  bool contains(const PixelWindow& o) const {
    return o.empty() || (o.x0 >= x0 && o.y0 >= y0 && o.x1 <= x1 && o.y1 <= y1);
  }
  /// The smallest box holding both.
  PixelWindow united(const PixelWindow& o) const {
    if (empty()) return o;
    if (o.empty()) return *this;
    return {std::min(x0, o.x0), std::min(y0, o.y0), std::max(x1, o.x1), std::max(y1, o.y1)};
  }
  PixelWindow intersected(const PixelWindow& o) const {
    return {std::max(x0, o.x0), std::max(y0, o.y0), std::min(x1, o.x1), std::min(y1, o.y1)};
  }
  bool operator==(const PixelWindow& o) const {
    return x0 == o.x0 && y0 == o.y0 && x1 == o.x1 && y1 == o.y1;
  }
};

struct ImageRgba {
  PixelWindow display;
  PixelWindow data;
  std::vector<float> rgba;  ///< data.width() x data.height() x 4, rows top to bottom

  ImageRgba() = default;
  ImageRgba(const PixelWindow& display_window, const PixelWindow& data_window)
      : display(display_window),
        data(data_window),
        rgba(static_cast<std::size_t>(std::max(0, data_window.width())) *
                 std::max(0, data_window.height()) * 4,
             0.0f) {}

  /// The four floats of absolute pixel (x, y), which must be inside the data window.
  float* at(int x, int y) {
    return rgba.data() + (static_cast<std::size_t>(y - data.y0) * data.width() + (x - data.x0)) * 4;
  }
  const float* at(int x, int y) const {
    return rgba.data() + (static_cast<std::size_t>(y - data.y0) * data.width() + (x - data.x0)) * 4;
  }
};

}  // namespace rivulet::comp
