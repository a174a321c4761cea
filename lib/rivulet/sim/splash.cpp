// Splashing above the Mundo et al. (1995) threshold, satellites at Clanet et al.'s (2004)
// spreading radius.
#include "rivulet/sim/splash.h"

#include <cmath>

#include "rivulet/sim/constants.h"
#include "rivulet/sim/rain.h"

namespace rivulet::sim {

double mundo_k(double d, double u_n) {
  const double we = kWaterDensity_kg_m3 * d * u_n * u_n / kWaterSurfaceTension_N_m;
  const double re = kWaterDensity_kg_m3 * d * u_n / kWaterViscosity_Pa_s;
  return std::sqrt(we) * std::sqrt(std::sqrt(re));
}

int splash_pieces(double d, double u_n, double ut_x, double ut_y, double min_volume_m3,
                  core::Rng& rng, std::array<SplashPiece, kSplashSatellites + 1>& out) {
  const double volume = sphere_volume_m3(d);
  out[0] = {0.0, 0.0, volume};
  const double satellite = volume * kSplashSatelliteShare / kSplashSatellites;
  if (mundo_k(d, u_n) <= kMundoSplashK || satellite < min_volume_m3) return 1;
  const double we = kWaterDensity_kg_m3 * d * u_n * u_n / kWaterSurfaceTension_N_m;
  const double spread_m = 0.45 * d * std::sqrt(std::sqrt(we));
  const double ut = std::hypot(ut_x, ut_y);
  const double heading = ut > 0 ? std::atan2(ut_y, ut_x) : 0.0;
  const double fan = kPi * u_n / (u_n + ut);  // all round for a head-on impact
  double kept = volume;
  for (int k = 1; k <= kSplashSatellites; ++k) {
    const double angle = heading + fan * rng.uniform(-1.0, 1.0);
    const double r = spread_m * rng.uniform(1.0, 2.0);
    out[k] = {r * std::cos(angle), r * std::sin(angle), satellite};
    kept -= satellite;
  }
  out[0].volume_m3 = kept;
  return kSplashSatellites + 1;
}

}  // namespace rivulet::sim
