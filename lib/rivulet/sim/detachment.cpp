// Detachment of hanging drops (thesis 2.5.3), pendant-drop capillary balance.
#include "rivulet/sim/detachment.h"

#include <algorithm>
#include <cmath>

#include "rivulet/sim/constants.h"

namespace rivulet::sim {

double adhesion_force_N(double a, double theta) {
  return 2.0 * kPi * a * kWaterSurfaceTension_N_m * std::sin(theta);
}

double pull_off_force_N(double mass_kg, double tilt_rad) {
  return std::max(0.0, -std::cos(tilt_rad)) * mass_kg * kGravity_m_s2;
}

bool detaches(double mass_kg, double tilt_rad, double a, double theta) {
  return pull_off_force_N(mass_kg, tilt_rad) > adhesion_force_N(a, theta);
}

}  // namespace rivulet::sim
