/// @file on_pane.h
/// @brief The water on the glass: the drops whose contact-disc centre lies on the pane
/// [0,W)x[0,H) (the test the stepper uses). Drops that ran off an edge are kept by the simulation
/// for their lifetime (thesis 21.1) while they fall away; the per-frame outputs (DESIGN.md
/// "Per-frame outputs": AOVs, the VDB level set and points) hold only the drops on the glass.
#pragma once

#include <vector>

#include "rivulet/sim/droplet.h"

namespace rivulet::sim {

/// True when (x_m, y_m) lies on the pane [0,width_m)x[0,height_m).
inline bool on_pane(double x_m, double y_m, double width_m, double height_m) {
  return x_m >= 0 && y_m >= 0 && x_m < width_m && y_m < height_m;
}

/// The drops of `drops` on the pane, in their order.
std::vector<Droplet> drops_on_pane(const std::vector<Droplet>& drops, double width_m,
                                   double height_m);

}  // namespace rivulet::sim
