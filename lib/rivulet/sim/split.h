/// @file split.h
/// @brief Splitting and pearling, how running drops shed water (thesis 13.3, 13.5, Algorithm 4;
/// Podgorski, Flesselles & Limat 2001): only a running drop ever splits. Past the art-direction
/// cap surface.max_radius_mm it parts into two halves along its path (the rear half where it
/// was, the front half on ahead, the way the force that moves it points); past the pearling
/// onset (pearling.h) it sheds a small pearl behind it, on its path, every contact diameter
/// travelled. Nothing is placed behind a drop where its water has not been.
#pragma once

#include <cstdint>

#include "rivulet/sim/droplet.h"

namespace rivulet::sim {

/// Unit vector pointing behind the drop, against its velocity; false (and (0, 0)) at rest.
bool behind_direction(const Droplet& d, double& ux, double& uy);

/// Algorithm 4 along the path: halves a running d and returns the rear half (id `new_id`) at
/// d's centre; d, the front half, moves 2.1 a ahead along its velocity (a = cbrt(cap_k V / 2),
/// the halves' base radius, so they do not touch).
Droplet split_in_two(Droplet& d, double cap_k, std::uint64_t new_id);

/// Takes `fraction` of a running d's volume as a resting pearl (id `new_id`) placed just
/// behind d.
Droplet shed_bead(Droplet& d, double fraction, double cap_k, std::uint64_t new_id);

}  // namespace rivulet::sim
