/// @file wind.h
/// @brief Wind on the drops: the air velocity at a point of the pane (a vector, the thesis's
/// target point of 13.4, and a flow map, summed) and aerodynamic drag
/// 1/2 rho_air C_d A |u - v| (u - v) on the cap's frontal area.
#pragma once

#include "rivulet/sim/friction.h"
#include "rivulet/sim/map2d.h"
#include "rivulet/sim/params.h"

namespace rivulet::sim {

/// Frontal area (m^2) of a spherical cap seen along the glass: the circular segment of the
/// sphere radius R and half-angle theta, R^2 (theta - sin theta cos theta).
double cap_frontal_area_m2(double base_radius_m, double contact_angle_rad);

/// Air velocity (m/s, pane plane) at (x, y) at `frame`: vector + target + flow map.
Vec2 wind_velocity_m_s(const WindParams& wind, const Map2D& flow_map, double pane_w_m,
                       double pane_h_m, double x_m, double y_m, double frame);

/// Throws ValueError when a loaded flow map (not empty) has fewer than the two channels of an air
/// velocity: "has 1 channel; a flow map needs 2 (air velocity x, y)".
void check_flow_map(const Map2D& flow_map);

/// The drag coefficient 1/2 rho_air C_d A |u - v| (kg/s) so that drag = D (u - v).
double drag_damping_kg_s(double frontal_area_m2, double drag_coefficient, Vec2 relative_m_s);

}  // namespace rivulet::sim
