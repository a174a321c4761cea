/// @file holdout.h
/// @brief Holdout mattes (`rivulet comp --holdout`): where a matte's value is 1 there are no
/// drops (a window frame, a wiper, an actor in front of the glass), so the comp there is the
/// plate; in between it blends linearly, in the working space, premultiplied. The drops, trails
/// and motion layers are held out by the same matte and the STMap blends to the identity.
#pragma once

#include <vector>

#include "rivulet/comp/compositor.h"
#include "rivulet/io/plate.h"

namespace rivulet::comp {

/// Matte values 0-1 over a plate's display window (row 0 at the top); 0 outside the image's
/// data window.
struct HoldoutMatte {
  io::PixelBox display;
  std::vector<float> values;  ///< display.width() * display.height()
  float at(int x, int y) const {
    return values[static_cast<std::size_t>(y - display.min_y) * display.width() +
                  (x - display.min_x)];
  }
};

/// The matte of an image: its alpha, or its first channel when it has no alpha, clamped to 0-1
/// (NaN as 0). Throws ValueError naming `image.path` when its display window differs from
/// `plate_display`.
HoldoutMatte holdout_matte(const io::Plate& image, const io::PixelBox& plate_display);

/// Holds the comp out where the matte is: beauty = comp (1 - m) + plate m (the plate
/// premultiplied, in the working space, as composite_frame() had it), the drops and trails layers
/// and every `extra_layers` plane (`channels` floats a pixel over the beauty's data window)
/// scaled by 1 - m, the STMap blended to where the pixel itself is.
void apply_holdout(CompResult& result, const io::Plate& plate, const HoldoutMatte& matte,
                   std::vector<std::pair<std::vector<float>*, int>> extra_layers = {});

/// Where the matte is 1, copies `plate` (as read, premultiplied) into `beauty`: for an output in
/// the plate's own colour space this gives back the plate's values exactly.
void restore_held_plate(io::Plate& beauty, const io::Plate& plate, const HoldoutMatte& matte);

}  // namespace rivulet::comp
