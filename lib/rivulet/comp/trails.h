/// @file trails.h
/// @brief Trails by frame blending (thesis 13.5, Algorithms 8-9): the last N frames' water
/// fields, oldest first, are blended dest = dest (1 - alpha) + src alpha, in linear values and in
/// pane space, and the current frame's drops are laid over the blend. The result is shaded once,
/// so a frame costs the same whatever its number, and it depends only on the AOVs of frames
/// k - N + 1 .. k: any frame rendered alone equals the same frame of a sequential run.
#pragma once

#include <vector>

#include "rivulet/comp/water_field.h"

namespace rivulet::comp {

/// One frame's AOV planes as the compositor reads them (pointers into float planes of
/// width x height, row 0 at the top). `wetness` may be null (no film).
struct WaterPlanes {
  int width = 0, height = 0;
  const float* mask = nullptr;
  const float* thickness_m = nullptr;
  const float* nx = nullptr;
  const float* ny = nullptr;
  const float* nz = nullptr;
  const float* wetness = nullptr;
};

struct TrailOptions {
  int frames = 1;       ///< N: frames blended, the current one included (1: no trails)
  double alpha = 0.07;  ///< the thesis's blending factor
};

/// The water to shade for the current frame, `history` holding the planes of frames
/// k - N + 1 .. k (oldest first; fewer at the start of a sequence), the last being the current
/// frame. All planes must have the current frame's size (ValueError otherwise).
WaterField blend_water(const std::vector<WaterPlanes>& history, const TrailOptions& options,
                       double pane_width_m, double pane_height_m);

}  // namespace rivulet::comp
