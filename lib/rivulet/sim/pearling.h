/// @file pearling.h
/// @brief Pearling of running drops (Podgorski, Flesselles & Limat 2001, PRL 87:036102; Le
/// Grand, Daerr & Limat 2005, JFM 541:293): the receding contact line cannot move faster than
/// the Cox-Voinov speed Ca_c = theta_r^3 / 90 (Ca = eta U / gamma; Snoeijer & Andreotti 2013).
/// Above it the rear of the drop forms a corner whose sides recede at that speed, so its
/// half-angle phi obeys Ca sin(phi) = Ca_c; the corner closes to the 60 degree opening at which
/// Podgorski et al. see it turn into a cusp that emits pearls, i.e. at Ca_p = Ca_c / sin(30 deg)
/// = 2 Ca_c. Pearls are left behind the drop, on its path.
#pragma once

namespace rivulet::sim {

/// Ca_c = theta_r^3 / 90: the fastest a receding line moves (the onset of the corner).
double corner_capillary_number(double receding_rad);
/// Half-angle (rad) of the rear corner at capillary number Ca: pi/2 (round) up to Ca_c, then
/// asin(Ca_c / Ca).
double corner_half_angle_rad(double capillary_number, double corner_ca);
/// Ca_p = 2 Ca_c: the capillary number above which the cusp pearls.
double pearling_capillary_number(double receding_rad);
/// The speed (m/s) of pearling onset for water, U_p = gamma Ca_p / eta.
double pearling_speed_m_s(double receding_rad);

}  // namespace rivulet::sim
