/// @file droplet.h
/// @brief The state of one droplet (DESIGN.md "Simulation model"), in SI units, pane coordinates
/// (x right, y up, metres, the pane is [0,W]x[0,H]).
#pragma once

#include <cstdint>

#include "rivulet/sim/contact_line.h"

namespace rivulet::sim {

struct Droplet {
  std::uint64_t id = 0;           ///< stable for the drop's life; merges keep the larger's id
  double x_m = 0, y_m = 0;        ///< centre of the contact disc on the pane
  double vx_m_s = 0, vy_m_s = 0;  ///< velocity in the pane plane
  double volume_m3 = 0;           ///< liquid volume (mass = rho_water * volume)
  double contact_angle_rad = 0;   ///< the angle its cap currently has (sets a and h from volume)
  double age_s = 0;               ///< time since it was emitted
  double off_pane_s = 0;          ///< time spent outside the pane (retired after a lifetime)
  bool moving = false;            ///< pinned (false) or sliding (true): hysteresis state
  double steer_tan = 0;           ///< meander heading: tan of its angle off the drive's direction
  double steer_travel_m = -1;     ///< slid since the last heading decision (< 0: none yet)
  double bead_travel_m = 0;       ///< distance slid pearling since it last shed a pearl
  double fed_m3 = 0;   ///< drops under a fifth of its size it swept up, fading (rivulet.h)
  double took_m2 = 0;  ///< film it took up per metre of its last substep's path (rivulet.h)
  ContactLine shape;   ///< its footprint (contact_line.h)
};

}  // namespace rivulet::sim
