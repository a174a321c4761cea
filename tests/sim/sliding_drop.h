/// @file sliding_drop.h
/// @brief The terminal speed of a cap sliding down a vertical window (45/15 degree glass),
/// solved by hand from the law friction.h states, for tests that need a drop at a known speed.
#pragma once

#include <cmath>

namespace rivulet::testing {

/// U = (rho V g - F0) / (beta w eta), F0 = 0.8 (pi/4) w gamma (cos 15 - cos 45), w = 2a of a cap
/// at the receding angle, beta = 100.
inline double window_terminal_speed(double volume_m3) {
  constexpr double kPi = 3.14159265358979323846, kDeg = kPi / 180;
  const double t = std::tan(15 * kDeg);
  const double a = std::cbrt(6 * volume_m3 / (kPi * t * (3 + t * t)));
  const double w = 2 * a;
  const double f0 = 0.8 * kPi / 4 * w * 0.072 * (std::cos(15 * kDeg) - std::cos(45 * kDeg));
  return (998.2 * volume_m3 * 9.80665 - f0) / (100 * w * 1e-3);
}

/// The volume (m^3) that slides down that window at `speed_m_s` (bisection on the above).
inline double window_volume_for_speed(double speed_m_s) {
  double lo = 1e-9, hi = 1e-6;
  for (int k = 0; k < 100; ++k) {
    const double v = 0.5 * (lo + hi);
    (window_terminal_speed(v) > speed_m_s ? hi : lo) = v;
  }
  return lo;
}

}  // namespace rivulet::testing
