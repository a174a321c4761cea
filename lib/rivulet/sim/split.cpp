// Splitting along the path (thesis Algorithm 4) and pearling of running drops (thesis 13.5;
// Podgorski, Flesselles & Limat 2001).
#include "rivulet/sim/split.h"

#include <cmath>

namespace rivulet::sim {

bool behind_direction(const Droplet& d, double& ux, double& uy) {
  const double s = std::sqrt(d.vx_m_s * d.vx_m_s + d.vy_m_s * d.vy_m_s);
  ux = uy = 0;
  if (!(s > 0)) return false;
  ux = -d.vx_m_s / s;
  uy = -d.vy_m_s / s;
  return true;
}

Droplet split_in_two(Droplet& d, double cap_k, std::uint64_t new_id) {
  double ux, uy;
  behind_direction(d, ux, uy);
  d.volume_m3 *= 0.5;
  const double reach = 2.1 * std::cbrt(cap_k * d.volume_m3);
  Droplet other = d;
  other.id = new_id;
  other.age_s = 0;
  d.x_m -= reach * ux;
  d.y_m -= reach * uy;
  return other;
}

Droplet shed_bead(Droplet& d, double fraction, double cap_k, std::uint64_t new_id) {
  double ux, uy;
  behind_direction(d, ux, uy);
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
  bead.steer_tan = 0;
  bead.steer_travel_m = -1;
  return bead;
}

}  // namespace rivulet::sim
