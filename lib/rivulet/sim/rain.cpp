// Rain drop sizes: Marshall-Palmer 1948, Gunn-Kinzer 1949 via Atlas et al. 1973.
#include "rivulet/sim/rain.h"

#include <algorithm>
#include <cmath>

#include "rivulet/sim/constants.h"

namespace rivulet::sim {

double marshall_palmer_lambda_per_mm(double rate_mm_h) {
  return 4.1 * std::pow(std::max(rate_mm_h, 1e-6), -0.21);
}

double terminal_speed_m_s(double d_mm) {
  return std::max(0.0, 9.65 - 10.3 * std::exp(-0.6 * d_mm));
}

double sample_marshall_palmer_m(core::Rng& rng, double rate_mm_h, double d_min_m, double d_max_m) {
  const double lambda = marshall_palmer_lambda_per_mm(rate_mm_h);
  const double lo = d_min_m * 1e3, hi = d_max_m * 1e3;
  // Inverse CDF of e^(-lambda D) truncated to [lo, hi].
  const double u = rng.uniform();
  const double e_lo = std::exp(-lambda * lo), e_hi = std::exp(-lambda * hi);
  const double d_mm = -std::log(e_lo - u * (e_lo - e_hi)) / lambda;
  return std::clamp(d_mm, lo, hi) * 1e-3;
}

double sample_rain_diameter_m(core::Rng& rng, double rate_mm_h, double d_min_m, double d_max_m) {
  const double v_max = terminal_speed_m_s(d_max_m * 1e3);
  for (int tries = 0; tries < 1000; ++tries) {
    const double d = sample_marshall_palmer_m(rng, rate_mm_h, d_min_m, d_max_m);
    if (rng.uniform() * v_max <= terminal_speed_m_s(d * 1e3)) return d;
  }
  return d_max_m;
}

double sphere_volume_m3(double d) {
  return kPi * d * d * d / 6.0;
}

}  // namespace rivulet::sim
