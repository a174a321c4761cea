/// @file split.h
/// @brief Splitting and beading, how trails bead up (thesis 13.3, 13.5, Algorithm 4):
/// a drop whose base radius reaches its max radius splits into two halves, the new one placed
/// just behind it; a drop sliding faster than its receding line can follow (the Cox-Voinov
/// instability, Ca > theta_r^3 / 90) sheds a small bead behind it every contact diameter
/// travelled.
#pragma once

#include <cstdint>

#include "rivulet/sim/droplet.h"

namespace rivulet::sim {

/// Unit vector pointing behind the drop: against its velocity, or at `rest_angle_rad` from +x
/// when it is at rest.
void behind_direction(const Droplet& d, double rest_angle_rad, double& ux, double& uy);

/// Algorithm 4: halves d and returns the other half (id `new_id`), centred 1.05 (a + a)
/// behind d, where a = cbrt(cap_k V / 2) is the halves' base radius.
Droplet split_in_two(Droplet& d, double cap_k, std::uint64_t new_id, double rest_angle_rad);

/// Takes `fraction` of d's volume as a resting bead (id `new_id`) placed just behind d.
Droplet shed_bead(Droplet& d, double fraction, double cap_k, std::uint64_t new_id);

}  // namespace rivulet::sim
