// Puddles: saturation of a large drop's height at 2 l_c sin(theta/2) (de Gennes,
// Brochard-Wyart & Quere 2004, 2.1.2), joined continuously to the spherical cap.
#include "rivulet/sim/puddle.h"

#include <algorithm>
#include <cmath>

#include "rivulet/sim/constants.h"

namespace rivulet::sim {

namespace {
// Below this h_cap / h_p the flattening changes the height by less than 2.5e-9: the cap as is.
constexpr double kCapOnly = 0.01;

// The saturated height for a cap of height h_cap, or h_cap itself when h_p is 0 or far above.
double saturated_height(double h_cap, double h_p) {
  if (h_p <= 0 || h_cap < kCapOnly * h_p) return h_cap;
  const double x = h_cap / h_p;
  const double x2 = x * x;
  return h_cap / std::sqrt(std::sqrt(1.0 + x2 * x2));
}

// Base radius of a cap of volume V and height h: V = pi h (3 a^2 + h^2) / 6.
double radius_for_height(double volume_m3, double h) {
  return std::sqrt(std::max(0.0, (6.0 * volume_m3 / (kPi * h) - h * h) / 3.0));
}
}  // namespace

double puddle_height_m(double contact_angle_rad, double tilt_rad) {
  const double c = std::cos(tilt_rad);
  if (c <= 1e-9) return 0.0;
  return 2.0 * kCapillaryLength_m * std::sin(0.5 * contact_angle_rad) / std::sqrt(c);
}

double drop_base_radius_m(double volume_m3, double cap_k, double tan_half, double h_p) {
  const double a = std::cbrt(cap_k * volume_m3);
  const double h_cap = a * tan_half;
  if (h_p <= 0 || h_cap < kCapOnly * h_p || volume_m3 <= 0) return a;
  return radius_for_height(volume_m3, saturated_height(h_cap, h_p));
}

DropShape drop_shape(double volume_m3, double theta, double cap_k, double tan_half, double h_p) {
  DropShape s;
  if (volume_m3 <= 0) return s;
  const double a = std::cbrt(cap_k * volume_m3);
  const double h_cap = a * tan_half;
  if (h_p <= 0 || h_cap < kCapOnly * h_p) {
    s.base_radius_m = a;
    s.height_m = h_cap;
    s.apparent_angle_rad = theta;
    return s;
  }
  s.height_m = saturated_height(h_cap, h_p);
  s.base_radius_m = radius_for_height(volume_m3, s.height_m);
  s.apparent_angle_rad = 2.0 * std::atan2(s.height_m, s.base_radius_m);
  return s;
}

}  // namespace rivulet::sim
