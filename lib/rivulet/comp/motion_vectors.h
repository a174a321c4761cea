/// @file motion_vectors.h
/// @brief The drops' motion as the comp writes it (DESIGN.md "Compositing", "Per-frame
/// outputs"): the AOVs' `forward` and `backward` vectors are in AOV pixels; the comp's motion
/// layers are in plate pixels, through the pane's placement (and the corner pin), so a vector
/// says where the water under a plate pixel is one frame later (forward) or earlier (backward).
/// Nuke's convention: u to the right, v up.
#pragma once

#include <vector>

#include "rivulet/comp/image/homography.h"
#include "rivulet/comp/pane_geometry.h"
#include "rivulet/io/plate.h"

namespace rivulet::comp {

/// Motion planes over the AOV raster (row 0 at the top), in AOV pixels, u right and v up, and
/// the drops' coverage (`mask.Y`).
struct PaneMotion {
  int width = 0, height = 0;
  double pane_width_m = 0, pane_height_m = 0;
  std::vector<float> forward_u, forward_v, backward_u, backward_v, coverage;
  /// The largest component of any vector, in AOV pixels.
  float max_abs_px() const;
};

/// Motion in plate pixels over `window`: six floats a pixel, forward u, v, A then backward u, v,
/// A, A being the drops' coverage there. (The third channel is what makes Blender's compositor
/// read the two-channel vectors: it maps `u v A` in that order.)
struct PlateMotion {
  static constexpr int kFloats = 6;
  io::PixelBox window;
  std::vector<float> vectors;
  const float* at(int x, int y) const {
    return vectors.data() +
           (static_cast<std::size_t>(y - window.min_y) * window.width() + (x - window.min_x)) *
               kFloats;
  }
};

/// The motion of the water under each pixel of `window` (absolute pixels of a plate whose
/// display window is `display`), mapped from the pane into plate pixels by `geometry` and, with
/// a corner pin, `pin` (geometry's pixels to the plate's). Zero where the AOVs have none.
PlateMotion plate_motion(const PaneMotion& motion, const PaneGeometry& geometry,
                         const io::PixelBox& display, const io::PixelBox& window,
                         const Homography* pin = nullptr);

}  // namespace rivulet::comp
