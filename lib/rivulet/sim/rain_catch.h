/// @file rain_catch.h
/// @brief Rain from a direction (DESIGN.md "Simulation model" step 1): rain.rate_mm_h R is
/// rainfall through a horizontal surface, as meteorologists measure it. A raindrop of diameter
/// D falls at its terminal speed v_t(D) (Gunn & Kinzer 1949); relative to the pane it moves at
/// u_rel = v_t(D) g_hat + air - pane velocity (camera frame: x right, y up the pane, z towards
/// the camera). The water of that size crossing the wet face per area and time is
/// R (u_rel . -n_hat) / v_t(D) (flux through a surface of normal n_hat, from the flux R / v_t
/// times the drops' relative velocity), and nothing when they move away from it. So a vertical
/// window in still air catches nothing, in a wind u towards it about R u / v_t, and a
/// windshield at speed more than R.
#pragma once

#include "rivulet/sim/params.h"

namespace rivulet::sim {

struct Vec3 {
  double x = 0, y = 0, z = 0;
};
inline double dot(Vec3 a, Vec3 b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}

/// The direction of gravity in the camera frame: (0, -sin tilt, cos tilt) with the water on the
/// far face (its outward normal -z), z mirrored with the water on the near face, so that below
/// 90 deg the weight presses the water onto the glass on either side.
Vec3 down_direction(double tilt_rad, DropsSide side);
/// The wet face's outward normal (into the air that carries the rain): -z far, +z near.
Vec3 wet_face_normal(DropsSide side);

/// What the rain meets: the direction of gravity, the wet face and the air's velocity relative
/// to the pane (wind.air_m_s - pane.velocity_m_s).
struct RainGeometry {
  Vec3 down, normal, air_rel_m_s;
};
RainGeometry rain_geometry(const PaneParams& pane, const WindParams& wind);

/// u_rel of a drop falling at v_t (m/s).
Vec3 rain_relative_velocity(const RainGeometry& g, double terminal_speed_m_s);
/// The catch factor (u_rel . -n_hat) / v_t, >= 0: the pane's rain over the horizontal rate.
double catch_factor(const RainGeometry& g, double terminal_speed_m_s);
/// The largest catch factor over the drop sizes [d_min, d_max] (it is monotonic in v_t, so one
/// of the two ends).
double max_catch_factor(const RainGeometry& g, double d_min_m, double d_max_m);
/// The volume-flux-weighted catch factor over the Marshall-Palmer flux distribution at rate R
/// on [d_min, d_max] (the pane's rain rate over R), by quadrature.
double mean_catch_factor(const RainGeometry& g, double rate_mm_h, double d_min_m, double d_max_m);

}  // namespace rivulet::sim
