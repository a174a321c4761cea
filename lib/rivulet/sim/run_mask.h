/// @file run_mask.h
/// @brief The run mask (`surface.run_mask`, docs/config.md "Maps"): an art-direction map of where
/// drops may run, beside `rain.emit_mask` (where rain lands). Its first channel is 1 where drops
/// run freely and 0 on a barrier (a window frame, a seal, a wiper's rest): a sliding drop whose
/// step would end where the mask is below one half stops where it was, as at a frame's edge.
#pragma once

#include "rivulet/sim/map2d.h"

namespace rivulet::sim {

/// Below this value of the mask's first channel a point is a barrier.
inline constexpr float kRunMaskThreshold = 0.5f;

/// True when a drop may be at (x_m, y_m) of a width_m x height_m pane: no mask, a point off the
/// pane (off the glass no mask applies), or a mask value of at least kRunMaskThreshold there.
/// The mask is sampled as rain.emit_mask is (u = x / width, v = y / height).
bool may_run_to(const Map2D& mask, double x_m, double y_m, double width_m, double height_m);

}  // namespace rivulet::sim
