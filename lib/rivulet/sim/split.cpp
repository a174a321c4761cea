// Splitting (thesis Algorithm 4) and beading of fast drops (thesis 13.5; Cox-Voinov line
// instability, Snoeijer & Andreotti 2013).
#include "rivulet/sim/split.h"

#include <cmath>

namespace rivulet::sim {

void behind_direction(const Droplet& d, double rest_angle_rad, double& ux, double& uy) {
  const double s = std::sqrt(d.vx_m_s * d.vx_m_s + d.vy_m_s * d.vy_m_s);
  if (s > 0) {
    ux = -d.vx_m_s / s;
    uy = -d.vy_m_s / s;
  } else {
    ux = std::cos(rest_angle_rad);
    uy = std::sin(rest_angle_rad);
  }
}

Droplet split_in_two(Droplet& d, double cap_k, std::uint64_t new_id, double rest_angle_rad) {
  double ux, uy;
  behind_direction(d, rest_angle_rad, ux, uy);
  d.volume_m3 *= 0.5;
  const double a = std::cbrt(cap_k * d.volume_m3);
  Droplet other = d;
  other.id = new_id;
  other.age_s = 0;
  other.x_m = d.x_m + 2.1 * a * ux;
  other.y_m = d.y_m + 2.1 * a * uy;
  return other;
}

Droplet shed_bead(Droplet& d, double fraction, double cap_k, std::uint64_t new_id) {
  double ux, uy;
  behind_direction(d, 0.5 * 3.14159265358979323846, ux, uy);
  Droplet bead = d;
  bead.id = new_id;
  bead.age_s = 0;
  bead.volume_m3 = d.volume_m3 * fraction;
  d.volume_m3 -= bead.volume_m3;
  const double reach = 1.05 * (std::cbrt(cap_k * d.volume_m3) + std::cbrt(cap_k * bead.volume_m3));
  bead.x_m = d.x_m + reach * ux;
  bead.y_m = d.y_m + reach * uy;
  bead.vx_m_s = bead.vy_m_s = 0;
  bead.moving = false;
  return bead;
}

}  // namespace rivulet::sim
