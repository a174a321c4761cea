/// @file motion_blur.h
/// @brief Motion blur of the drop layer (`rivulet comp --shutter`): each pixel of a
/// premultiplied RGBA image is spread evenly along its own path over the shutter interval,
/// centred on the frame: from p + backward·s/2 to p + forward·s/2 (s the shutter in frames), so
/// a drop moving N pixels while the shutter is open leaves a streak N pixels long, a resting
/// drop is unchanged, and the sum of alpha is kept. It reads only the frame's motion vectors,
/// never the simulation, so each frame is blurred alone.
#pragma once

#include "rivulet/comp/image/pixel_boxes.h"
#include "rivulet/comp/motion_vectors.h"

namespace rivulet::comp {

/// Smears `image` in place over its data window; `motion` (plate pixels, v up) covers the same
/// window. Pixels carried beyond the data window are lost. No-op for shutter <= 0.
void motion_blur(io::Plate& image, const PlateMotion& motion, double shutter);

}  // namespace rivulet::comp
