/// @file mip_pyramid.h
/// @brief A box-filtered mip pyramid of a working image, for sampling the plate through drops
/// (which minify it strongly: the image through a drop is small and inverted) without aliasing,
/// and for the soft blur of the wet film and fog. Coordinates are continuous absolute pixel
/// coordinates of level 0 (pixel (x, y) has its centre at (x + 0.5, y + 0.5)); outside the data
/// window every level is black and transparent.
#pragma once

#include <array>
#include <vector>

#include "rivulet/comp/image/pixel_boxes.h"

namespace rivulet::comp {

using Rgba = std::array<float, 4>;

class MipPyramid {
 public:
  /// Level 0 is `image` itself (held by reference: it must outlive the pyramid); up to
  /// `max_levels` further levels, each half the size of the one before (2x2 box).
  MipPyramid(const io::Plate& image, int max_levels = 8);

  int levels() const { return 1 + static_cast<int>(levels_.size()); }
  /// Bilinear sample of level 0.
  Rgba bilinear(double u, double v) const { return sample_level(0, u, v); }
  /// Trilinear sample with a filter footprint `width_px` level-0 pixels wide (<= 1: bilinear).
  Rgba filtered(double u, double v, double width_px) const;

 private:
  struct Level {
    int min_x = 0, min_y = 0, width = 0, height = 0;  ///< origin in level pixels, size
    std::vector<float> rgba;
  };
  Rgba sample_level(int level, double u, double v) const;

  const io::Plate& base_;
  std::vector<Level> levels_;
};

}  // namespace rivulet::comp
