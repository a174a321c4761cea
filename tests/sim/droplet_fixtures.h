/// @file droplet_fixtures.h
/// @brief A drop at rest for tests of the modules that rasterise or mesh drops (field, io).
#pragma once

#include "rivulet/sim/droplet.h"

namespace rivulet::testing {

/// A drop centred at (x, y) metres on the pane, of `volume_ul` microlitres, at contact angle
/// `theta_deg`.
inline sim::Droplet drop_at(double x, double y, double volume_ul, double theta_deg) {
  sim::Droplet d;
  d.x_m = x;
  d.y_m = y;
  d.volume_m3 = volume_ul * 1e-9;
  d.contact_angle_rad = theta_deg * 3.14159265358979323846 / 180;
  return d;
}

}  // namespace rivulet::testing
