// Evaporation: Hu & Larson 2002; vapour pressure after Buck 1996; diffusivity after
// Massman 1998 (power law in T).
#include "rivulet/sim/evaporation.h"

#include <algorithm>
#include <cmath>

#include "rivulet/sim/constants.h"

namespace rivulet::sim {

double saturation_vapour_pressure_Pa(double t_c) {
  return 611.21 * std::exp((18.678 - t_c / 234.5) * (t_c / (257.14 + t_c)));
}

double saturated_vapour_density_kg_m3(double t_c) {
  constexpr double kMolarMassWater_kg_mol = 0.018015;
  constexpr double kGasConstant_J_mol_K = 8.314462618;
  return saturation_vapour_pressure_Pa(t_c) * kMolarMassWater_kg_mol /
         (kGasConstant_J_mol_K * (t_c + 273.15));
}

double vapour_diffusivity_m2_s(double t_c) {
  return 2.5e-5 * std::pow((t_c + 273.15) / 293.15, 1.75);
}

double evaporation_drive_kg_m_s(double humidity, double t_c) {
  return vapour_diffusivity_m2_s(t_c) * std::max(0.0, 1.0 - humidity) *
         saturated_vapour_density_kg_m3(t_c);
}

double hu_larson_shape(double theta) {
  return 0.27 * theta * theta + 1.30;
}

double drop_evaporation_kg_s(double a, double theta, double drive) {
  return kPi * a * drive * hu_larson_shape(theta);
}

double film_evaporation_kg_m2_s(double drive) {
  return 1.30 * drive / kCapillaryLength_m;
}

}  // namespace rivulet::sim
