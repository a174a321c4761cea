/// @file pinning.h
/// @brief Pinning by contact-angle hysteresis as a constraint (DESIGN.md "Forces and
/// constraints"): Furmidge's retention force k w gamma (cos theta_r - cos theta_a) is the
/// thesis's static critical mass (16.2.2) written as a force; a moving drop keeps the lower
/// kinetic F0 = dynamic_ratio * retention, the thesis's dynamic critical mass (16.2.3).
#pragma once

namespace rivulet::sim {

/// Furmidge retention force (N) of a drop of contact width w (m).
double furmidge_retention_N(double contact_width_m, double receding_rad, double advancing_rad);

/// True when a resting drop starts: the driving force beats the static retention.
inline bool starts_sliding(double driving_N, double retention_N) {
  return driving_N > retention_N;
}

}  // namespace rivulet::sim
