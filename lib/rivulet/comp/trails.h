/// @file trails.h
/// @brief Trails by frame blending (thesis 13.5, Algorithms 8-9): the last N frames' water
/// fields, oldest first, are blended dest = dest (1 - alpha) + src alpha, in linear values and in
/// pane space, and the current frame's drops are laid over the blend. The result is shaded once,
/// so a frame costs the same whatever its number, and it depends only on the AOVs of frames
/// k - N + 1 .. k: any frame rendered alone equals the same frame of a sequential run.
#pragma once

#include <vector>

#include "rivulet/comp/water_field.h"
#include "rivulet/field/aov_frame.h"

namespace rivulet::comp {

struct TrailOptions {
  int frames = 1;       ///< N: frames blended, the current one included (1: no trails)
  double alpha = 0.07;  ///< the thesis's blending factor
};

/// The water to shade for the current frame. `current` needs mask, thickness and N (wetness is
/// optional); its planes are taken over. `earlier` holds frames k - N + 1 .. k - 1 (oldest first;
/// fewer at the start of a sequence; more than N - 1 are ignored from the front), each with
/// mask, thickness and N, the size of `current` (ValueError otherwise). Non-finite values are
/// read as no water. Where the current frame has film (wetness > 0) and no drop, the film's
/// slope (film_gx, film_gy) is taken from the current frame's normals, whatever the trails.
WaterField blend_water(field::AovFrame&& current,
                       const std::vector<const field::AovFrame*>& earlier,
                       const TrailOptions& options, double pane_width_m, double pane_height_m);

}  // namespace rivulet::comp
