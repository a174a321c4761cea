// Corners, cusps and pearls of running drops (Podgorski, Flesselles & Limat 2001).
#include "rivulet/sim/pearling.h"

#include <cmath>

#include "rivulet/sim/constants.h"

namespace rivulet::sim {

namespace {
constexpr double kCuspHalfAngle_rad = kPi / 6.0;  // the 60 degree opening of the cusp
}

double corner_capillary_number(double receding_rad) {
  return receding_rad * receding_rad * receding_rad / 90.0;
}

double corner_half_angle_rad(double ca, double corner_ca) {
  if (ca <= corner_ca) return 0.5 * kPi;
  return std::asin(corner_ca / ca);
}

double pearling_capillary_number(double receding_rad) {
  return corner_capillary_number(receding_rad) / std::sin(kCuspHalfAngle_rad);
}

double pearling_speed_m_s(double receding_rad) {
  return kWaterSurfaceTension_N_m / kWaterViscosity_Pa_s * pearling_capillary_number(receding_rad);
}

}  // namespace rivulet::sim
