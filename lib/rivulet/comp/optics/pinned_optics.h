/// @file pinned_optics.h
/// @brief A corner-pinned pane (`--corner-pin`): the drops are traced in a virtual frame the
/// pane fills, square on to the camera, and that frame is mapped onto the tracked window of the
/// plate through the corner pin's homography (docs/comp.md "Corner pin"). A plate pixel is taken
/// back into the virtual frame, traced there, and where the ray lands goes forward onto the plate.
#pragma once

#include "rivulet/comp/image/homography.h"
#include "rivulet/comp/optics/drop_optics.h"

namespace rivulet::comp {

class PinnedOptics : public DropOptics {
 public:
  /// `to_plate` maps virtual-frame pixel coordinates to plate pixel coordinates.
  PinnedOptics(const DropOptics& inner, const Homography& to_plate);
  DropSample trace(double px, double py) const override;

 private:
  const DropOptics& inner_;
  Homography to_plate_, to_virtual_;
};

}  // namespace rivulet::comp
