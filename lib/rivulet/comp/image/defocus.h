/// @file defocus.h
/// @brief Defocus of the drop layer (DESIGN.md "Compositing" step 6): drops on a pane half a
/// metre away are soft when the lens is focused on the street. The circle of confusion comes from
/// PaneGeometry::coc_px; the blur is two passes of a box filter each way (a tent, close to a
/// disc of that diameter), on premultiplied RGBA so edges fade correctly.
#pragma once

#include "rivulet/comp/image/pixel_boxes.h"

namespace rivulet::comp {

/// Blurs `image` in place over its data window with a kernel of about `diameter_px` (no-op
/// below 1 pixel). Pixels beyond the data window count as transparent black.
void defocus_blur(io::Plate& image, double diameter_px);

}  // namespace rivulet::comp
