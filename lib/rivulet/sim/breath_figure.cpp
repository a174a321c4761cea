// Breath figures: uniform condensation shared among drops (Beysens & Knobler 1986).
#include "rivulet/sim/breath_figure.h"

namespace rivulet::sim {

CondensationSplit condensation_split(double q_m_s, double area_m2, double dt_s, std::size_t n_drops,
                                     double nucleation) {
  CondensationSplit s;
  const double total = q_m_s * area_m2 * dt_s;
  if (total <= 0) return s;
  if (n_drops == 0) {
    s.nuclei_m3 = total;
    return s;
  }
  s.nuclei_m3 = nucleation * total;
  s.per_drop_m3 = (total - s.nuclei_m3) / static_cast<double>(n_drops);
  return s;
}

}  // namespace rivulet::sim
