// Meandering: thesis Algorithm 2, cases A, B and C.
#include "rivulet/sim/meander.h"

#include <cmath>

namespace rivulet::sim {

double meander_w1(double tilt_rad, int k) {
  return k == 0 ? 1.0 : 1.0 - 0.025 * std::abs(std::sin(tilt_rad));
}

int choose_meander(const MeanderCells& c, double tilt_rad) {
  std::array<bool, 3> wet{};
  int n_wet = 0;
  for (int n = 0; n < 3; ++n) {
    wet[n] = c.exists[n] && c.film_m[n] > kWetFilm_m;
    n_wet += wet[n] ? 1 : 0;
  }
  if (n_wet == 1) {  // case A
    return wet[0] ? -1 : (wet[1] ? 0 : 1);
  }
  if (n_wet > 1) {  // case B
    if (wet[1]) return 0;
    if (c.film_m[0] > c.film_m[2]) return -1;
    if (c.film_m[2] > c.film_m[0]) return 1;
    return 0;
  }
  // case C: strict maxima as in the thesis; ties keep going straight down
  std::array<double, 3> d{};
  for (int n = 0; n < 3; ++n) {
    d[n] = c.exists[n] ? meander_w1(tilt_rad, n - 1) * c.affinity[n] : -1.0;
  }
  if (d[0] > d[1] && d[0] > d[2]) return -1;
  if (d[2] > d[1] && d[2] > d[0]) return 1;
  return 0;
}

}  // namespace rivulet::sim
