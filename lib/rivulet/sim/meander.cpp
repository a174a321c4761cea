// Meandering: thesis Algorithm 2, cases A, B and C, over a continuous fan of headings.
#include "rivulet/sim/meander.h"

#include <algorithm>
#include <cmath>

namespace rivulet::sim {

std::array<double, kMeanderHeadings> meander_offsets_rad(double max_offset_rad, double jitter) {
  std::array<double, kMeanderHeadings> out{};
  const double spacing = 2.0 * max_offset_rad / (kMeanderHeadings - 1);
  for (int k = 0; k < kMeanderHeadings; ++k) {
    out[k] = -max_offset_rad + (k + jitter) * spacing;
  }
  return out;
}

double meander_w1(double tilt_rad, double offset_rad, double max_offset_rad) {
  if (max_offset_rad <= 0) return 1.0;
  const double side = std::min(1.0, std::abs(offset_rad) / max_offset_rad);
  return 1.0 - 0.025 * std::abs(std::sin(tilt_rad)) * side;
}

int choose_heading(const MeanderFan& fan, double tilt_rad, double max_offset_rad) {
  int straight = -1, n_wet = 0, wettest = -1;
  for (int k = 0; k < kMeanderHeadings; ++k) {
    if (!fan[k].exists) continue;
    if (straight < 0 || std::abs(fan[k].offset_rad) < std::abs(fan[straight].offset_rad)) {
      straight = k;
    }
    if (fan[k].film_m > kWetFilm_m) {
      ++n_wet;
      if (wettest < 0 || fan[k].film_m > fan[wettest].film_m) wettest = k;
    }
  }
  if (straight < 0) return kMeanderHeadings / 2;  // nothing ahead on the pane
  if (n_wet == 1) return wettest;                 // case A
  if (n_wet > 1) {                                // case B
    return fan[straight].film_m > kWetFilm_m ? straight : wettest;
  }
  // case C: strict maxima as in the thesis; ties keep the straightest
  int best = straight;
  double best_d =
      meander_w1(tilt_rad, fan[straight].offset_rad, max_offset_rad) * fan[straight].affinity;
  for (int k = 0; k < kMeanderHeadings; ++k) {
    if (!fan[k].exists || k == straight) continue;
    const double d = meander_w1(tilt_rad, fan[k].offset_rad, max_offset_rad) * fan[k].affinity;
    if (d > best_d) {
      best = k;
      best_d = d;
    }
  }
  return best;
}

}  // namespace rivulet::sim
