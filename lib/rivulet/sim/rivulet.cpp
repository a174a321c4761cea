// Duffy & Moffatt's thin rivulet and the onset of rivulets behind fed running drops (rivulet.h).
#include "rivulet/sim/rivulet.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "rivulet/sim/constants.h"

namespace rivulet::sim {

double rivulet_onset_section_m2(double speed_m_s, double sin_tilt, double theta_rad,
                                double drop_width_m) {
  const double drive = 3.0 * kWaterDensity_kg_m3 * kGravity_m_s2 * sin_tilt * theta_rad;
  if (!(drive > 0)) return std::numeric_limits<double>::infinity();
  const double keeps_up = 35.0 * kWaterViscosity_Pa_s * speed_m_s / drive;
  const double as_wide = theta_rad * drop_width_m * drop_width_m / 6.0;
  return std::max(keeps_up, as_wide);
}

double rivulet_onset_flow_m3_s(double speed_m_s, double sin_tilt, double theta_rad,
                               double drop_width_m) {
  return rivulet_onset_section_m2(speed_m_s, sin_tilt, theta_rad, drop_width_m) * speed_m_s;
}

double rivulet_width_m(double section_m2, double theta_rad) {
  return std::sqrt(6.0 * section_m2 / theta_rad);
}

double rivulet_flow_m3_s(double width_m, double sin_tilt, double theta_rad) {
  const double w2 = width_m * width_m;
  return kWaterDensity_kg_m3 * kGravity_m_s2 * sin_tilt * theta_rad * theta_rad * theta_rad * w2 *
         w2 / (420.0 * kWaterViscosity_Pa_s);
}

}  // namespace rivulet::sim
