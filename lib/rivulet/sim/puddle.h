/// @file puddle.h
/// @brief Puddles: a sessile drop larger than the capillary length stops growing in height and
/// spreads instead; its height saturates at h_p = 2 l_c sin(theta/2) (de Gennes,
/// Brochard-Wyart & Quere, "Capillarity and Wetting Phenomena", 2004, section 2.1.2), with l_c
/// taken along the weight's component pressing the water onto the glass
/// (l_c / sqrt(cos tilt)). Small drops keep the spherical cap of cap.h; the drop's shape is a
/// cap whose height h = h_cap / (1 + (h_cap / h_p)^4)^(1/4) follows the cap below l_c and the
/// puddle height beyond it, continuously; volume is kept, so the base radius grows instead.
#pragma once

namespace rivulet::sim {

/// Puddle height (m) 2 l_c sin(theta/2) / sqrt(cos tilt) for contact angle theta; 0 (no
/// saturation) when the weight does not press the water onto the glass (tilt >= 90 deg).
double puddle_height_m(double contact_angle_rad, double tilt_rad);

/// The shape a drop of volume V has: base radius, height and the apparent angle of the cap
/// drawn through them (= theta for small drops, flatter for puddles).
struct DropShape {
  double base_radius_m = 0;
  double height_m = 0;
  double apparent_angle_rad = 0;
};

/// The shape of volume V at contact angle theta (t = tan(theta/2), cap_k = 6 / (pi t (3 + t^2))
/// so that the cap's base radius is cbrt(cap_k V)) under puddle height h_p (0: none).
DropShape drop_shape(double volume_m3, double contact_angle_rad, double cap_k,
                     double tan_half_angle, double puddle_height_m);

/// Base radius (m) alone: the same as drop_shape(...).base_radius_m, cheaper (no angle).
double drop_base_radius_m(double volume_m3, double cap_k, double tan_half_angle,
                          double puddle_height_m);

}  // namespace rivulet::sim
