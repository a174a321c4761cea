/// @file premultiplied_color.h
/// @brief Colour conversion of premultiplied RGBA images (DESIGN.md "Compositing" steps 1 and
/// 8): RGB is divided by alpha before an OCIO transform and multiplied again after, so a log
/// or display transform never sees premultiplied values. Where alpha is 0 the RGB is left as it
/// is (emission with no coverage, as in OpenEXR's CandleGlass) and converted as such.
#pragma once

#include <optional>
#include <string>

#include "rivulet/color/color_system.h"
#include "rivulet/io/plate.h"

namespace rivulet::comp {

/// Where an image is converted to: a colour space, or a display and view.
struct ColorTarget {
  std::string colorspace;  ///< used when display is empty
  std::string display, view;
};

/// Converts `image` (premultiplied when `premultiplied`) from `from` to `to` in place. A
/// conversion between identical names is skipped (bit-exact). A transform can make NaN or Inf
/// of finite values (a linear plate read as log overflows the log curve's inverse): those are
/// replaced as a plate's are (NaN by 0, ±Inf by ±65504, the largest half) right after the
/// transform, before premultiplying again, so none reach an output. Returns how many values
/// were replaced.
long convert_premultiplied(io::Plate& image, bool premultiplied, const color::ColorSystem& colors,
                           const std::string& from, const ColorTarget& to);

}  // namespace rivulet::comp
