/// @file cap.h
/// @brief Spherical-cap geometry of a sessile drop: base radius a, contact angle theta,
/// height h = a tan(theta/2), sphere radius R = a / sin(theta), V = pi h (3a^2 + h^2) / 6.
#pragma once

namespace rivulet::sim {

struct Cap {
  double base_radius_m = 0;    ///< a
  double height_m = 0;         ///< h
  double sphere_radius_m = 0;  ///< R (infinite for theta -> 0; capped at a large value)
};

/// Volume of a cap with base radius a and contact angle theta (radians, 0 < theta < pi).
double cap_volume_m3(double base_radius_m, double contact_angle_rad);
/// The cap of a given volume and contact angle (inverse of cap_volume_m3).
Cap cap_from_volume(double volume_m3, double contact_angle_rad);
/// Height of the cap surface above the glass at distance r from the centre (0 outside a).
double cap_height_at(const Cap& cap, double r_m);

}  // namespace rivulet::sim
