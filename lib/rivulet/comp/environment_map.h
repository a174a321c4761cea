/// @file environment_map.h
/// @brief What the water reflects (`--env FILE`, DESIGN.md "Compositing" step 6, the issue's
/// "Fresnel reflection of an environment image"): a lat-long (equirectangular) image looked up
/// by the direction of the reflected ray, or one uniform colour when no image is given.
/// Directions are in the camera's frame (x right, y up, z towards the camera, which looks down
/// -z): the image's centre is straight ahead (-z), its top straight up (+y), its left and right
/// edges straight behind the camera (+z), where most reflections off the pane go.
#pragma once

#include <array>
#include <vector>

#include "rivulet/comp/optics/optics.h"
#include "rivulet/io/plate.h"

namespace rivulet::comp {

class EnvironmentMap {
 public:
  /// A uniform environment.
  explicit EnvironmentMap(const std::array<float, 3>& rgb);
  /// A lat-long image, already in the working space (alpha is ignored; not premultiplied).
  explicit EnvironmentMap(const io::Plate& image);

  /// Radiance seen along unit direction `d` (bilinear, wrapping around in longitude).
  std::array<float, 3> lookup(const Vec3& d) const;
  bool uniform() const { return pixels_.empty(); }

 private:
  std::array<float, 3> rgb_{0, 0, 0};
  int width_ = 0, height_ = 0;
  std::vector<float> pixels_;  ///< RGB rows top to bottom
};

}  // namespace rivulet::comp
