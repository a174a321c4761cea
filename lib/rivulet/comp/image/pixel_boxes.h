/// @file pixel_boxes.h
/// @brief Set operations on io::PixelBox (OpenEXR's inclusive windows) and blank images over
/// them, as the compositor needs them to grow an output data window over the drops.
#pragma once

#include <algorithm>
#include <cstddef>

#include "rivulet/io/plate.h"

namespace rivulet::comp {

inline bool contains(const io::PixelBox& b, int x, int y) {
  return x >= b.min_x && x <= b.max_x && y >= b.min_y && y <= b.max_y;
}
/// True when `inner` lies inside `outer` (an empty box lies inside every box).
inline bool contains(const io::PixelBox& outer, const io::PixelBox& inner) {
  return inner.empty() || (inner.min_x >= outer.min_x && inner.min_y >= outer.min_y &&
                           inner.max_x <= outer.max_x && inner.max_y <= outer.max_y);
}
/// The smallest box holding both.
inline io::PixelBox united(const io::PixelBox& a, const io::PixelBox& b) {
  if (a.empty()) return b;
  if (b.empty()) return a;
  return {std::min(a.min_x, b.min_x), std::min(a.min_y, b.min_y), std::max(a.max_x, b.max_x),
          std::max(a.max_y, b.max_y)};
}
inline io::PixelBox intersected(const io::PixelBox& a, const io::PixelBox& b) {
  return {std::max(a.min_x, b.min_x), std::max(a.min_y, b.min_y), std::min(a.max_x, b.max_x),
          std::min(a.max_y, b.max_y)};
}
inline int box_width(const io::PixelBox& b) {
  return static_cast<int>(b.width());
}
inline int box_height(const io::PixelBox& b) {
  return static_cast<int>(b.height());
}

/// A transparent black RGBA image over `data` in the frame `display`.
inline io::Plate blank_image(const io::PixelBox& display, const io::PixelBox& data) {
  io::Plate img;
  img.display_window = display;
  img.data_window = data;
  img.has_alpha = true;
  img.premultiplied = true;
  if (!data.empty())
    img.rgba.assign(static_cast<std::size_t>(data.width() * data.height()) * 4, 0.0f);
  return img;
}

}  // namespace rivulet::comp
