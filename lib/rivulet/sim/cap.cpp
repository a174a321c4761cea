// Spherical-cap geometry (DESIGN.md "Simulation model": V = pi h (3a^2 + h^2) / 6).
#include "rivulet/sim/cap.h"

#include <algorithm>
#include <cmath>

namespace rivulet::sim {

namespace {
constexpr double kPi = 3.14159265358979323846;
}

double cap_volume_m3(double base_radius_m, double contact_angle_rad) {
  const double a = base_radius_m;
  const double h = a * std::tan(0.5 * contact_angle_rad);
  return kPi * h * (3.0 * a * a + h * h) / 6.0;
}

Cap cap_from_volume(double volume_m3, double contact_angle_rad) {
  Cap cap;
  if (volume_m3 <= 0) return cap;
  // With t = tan(theta/2), h = a t and V = pi a^3 t (3 + t^2) / 6, so a is a cube root.
  const double t = std::tan(0.5 * std::clamp(contact_angle_rad, 1e-4, kPi - 1e-4));
  const double a = std::cbrt(6.0 * volume_m3 / (kPi * t * (3.0 + t * t)));
  cap.base_radius_m = a;
  cap.height_m = a * t;
  const double s = std::sin(std::clamp(contact_angle_rad, 1e-4, kPi - 1e-4));
  cap.sphere_radius_m = a / s;
  return cap;
}

double cap_height_at(const Cap& cap, double r_m) {
  if (r_m >= cap.base_radius_m) return 0.0;
  const double R = cap.sphere_radius_m;
  // The sphere's centre is at depth R - h below the top: z(r) = sqrt(R^2 - r^2) - (R - h).
  return std::max(0.0, std::sqrt(std::max(0.0, R * R - r_m * r_m)) - (R - cap.height_m));
}

}  // namespace rivulet::sim
