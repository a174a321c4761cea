/// @file constants.h
/// @brief Physical constants of water and air at room conditions, SI units.
#pragma once

namespace rivulet::sim {

constexpr double kPi = 3.14159265358979323846;
constexpr double kGravity_m_s2 = 9.80665;
constexpr double kWaterDensity_kg_m3 = 998.2;  ///< at 20 C
constexpr double kWaterSurfaceTension_N_m = 0.072;
constexpr double kWaterViscosity_Pa_s = 1.0e-3;  ///< at 20 C
constexpr double kAirDensity_kg_m3 = 1.204;      ///< at 20 C, sea level
/// Capillary length sqrt(gamma / (rho g)), about 2.7 mm.
constexpr double kCapillaryLength_m = 2.7121e-3;
/// Furmidge's retention prefactor k (DESIGN.md "Simulation model": k ~ pi/4).
constexpr double kFurmidgeK = kPi / 4.0;

}  // namespace rivulet::sim
