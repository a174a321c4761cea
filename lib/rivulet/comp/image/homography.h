/// @file homography.h
/// @brief The plane-to-plane projective map of a corner pin (Heckbert, "Fundamentals of Texture
/// Mapping and Image Warping", 1989, 2.2.3: the square-to-quadrilateral mapping in closed form),
/// used to place the pane on a tracked window (`--corner-pin`, DESIGN.md "Compositing" step 2).
#pragma once

#include <array>

#include "rivulet/comp/pane_geometry.h"

namespace rivulet::comp {

class Homography {
 public:
  /// The identity.
  Homography();
  /// The map taking the rectangle [0, width] x [0, height] (y down) onto the quadrilateral whose
  /// corners are the images of (0, height), (width, height), (width, 0), (0, 0) — bottom-left,
  /// bottom-right, top-right, top-left of the rectangle. Throws ValueError when the
  /// quadrilateral is degenerate (three corners in a line) or not convex.
  static Homography rect_to_quad(double width, double height, const std::array<Vec2, 4>& corners);

  Vec2 apply(const Vec2& p) const;
  Homography inverse() const;

 private:
  std::array<double, 9> m_;  ///< row-major: (x, y, w) = M (u, v, 1)
};

}  // namespace rivulet::comp
