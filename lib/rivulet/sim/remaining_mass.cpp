// Kaneda remaining mass (thesis 9.2; Kaneda et al. 1993, section 2.1).
#include "rivulet/sim/remaining_mass.h"

#include <algorithm>

namespace rivulet::sim {

double remaining_mass_kg(double mass_kg, double f, const KanedaParams& p) {
  const double lower = f * p.m_min_kg;
  double left;
  if (mass_kg < lower) {
    left = mass_kg;
  } else if (mass_kg <= lower + (p.m_max_kg - p.m_min_kg) / p.w2) {
    left = p.w2 * f * (mass_kg - lower) + lower;
  } else {
    left = f * p.m_max_kg;
  }
  return std::clamp(left, 0.0, mass_kg);
}

}  // namespace rivulet::sim
