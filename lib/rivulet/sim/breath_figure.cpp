// Breath figures: uniform condensation shared among drops (Beysens & Knobler 1986).
#include "rivulet/sim/breath_figure.h"

#include <algorithm>

namespace rivulet::sim {

CondensationSplit condensation_split(double q_m_s, double area_m2, double dt_s, std::size_t n_drops,
                                     double nucleation, double fog) {
  CondensationSplit s;
  const double total = q_m_s * area_m2 * dt_s;
  if (total <= 0) return s;
  s.fog_m3 = fog * total;
  const double rest = total - s.fog_m3;
  if (n_drops == 0) {
    s.nuclei_m3 = rest;
    return s;
  }
  s.nuclei_m3 = std::min(rest, nucleation * total);
  s.per_drop_m3 = (rest - s.nuclei_m3) / static_cast<double>(n_drops);
  return s;
}

}  // namespace rivulet::sim
