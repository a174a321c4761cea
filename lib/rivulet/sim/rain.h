/// @file rain.h
/// @brief Raindrop sizes: Marshall & Palmer (1948) N(D) = 8000 e^(-Lambda D) m^-3 mm^-1 with
/// Lambda = 4.1 R^-0.21 mm^-1, and the flux of drops reaching the glass N(D) v_t(D), terminal
/// speeds from Gunn & Kinzer (1949) as fitted by Atlas, Srivastava & Sekhon (1973):
/// v_t = 9.65 - 10.3 e^(-0.6 D) m/s (D in mm).
#pragma once

#include "rivulet/core/rng.h"

namespace rivulet::sim {

/// Lambda (1/mm) of the Marshall-Palmer distribution at rain rate R (mm/h, > 0).
double marshall_palmer_lambda_per_mm(double rate_mm_h);
/// Terminal fall speed (m/s) of a raindrop of diameter D (mm), >= 0.
double terminal_speed_m_s(double diameter_mm);
/// A diameter (m) drawn from N(D) alone on [d_min, d_max] (truncated exponential).
double sample_marshall_palmer_m(core::Rng& rng, double rate_mm_h, double d_min_m, double d_max_m);
/// A diameter (m) drawn from the flux distribution N(D) v_t(D) on [d_min, d_max] (rejection
/// against v_t's maximum).
double sample_rain_diameter_m(core::Rng& rng, double rate_mm_h, double d_min_m, double d_max_m);
/// Volume (m^3) of a sphere of diameter D.
double sphere_volume_m3(double diameter_m);

}  // namespace rivulet::sim
