// Spherical-cap geometry: V = pi h (3a^2 + h^2) / 6 with h = a tan(theta/2).
#include "rivulet/sim/cap.h"

#include <cmath>

#include <gtest/gtest.h>

namespace rivulet::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;

TEST(Cap, HemisphereByHand) {
  // theta = 90 deg: h = a, V = 2/3 pi a^3.
  const double a = 2e-3;
  EXPECT_NEAR(cap_volume_m3(a, kPi / 2), 2.0 / 3.0 * kPi * a * a * a, 1e-18);
  const Cap c = cap_from_volume(2.0 / 3.0 * kPi * a * a * a, kPi / 2);
  EXPECT_NEAR(c.base_radius_m, a, 1e-12);
  EXPECT_NEAR(c.height_m, a, 1e-12);
  EXPECT_NEAR(c.sphere_radius_m, a, 1e-12);
}

TEST(Cap, RoundTripAcrossAngles) {
  for (double deg : {5.0, 15.0, 45.0, 92.5, 105.0, 150.0}) {
    const double theta = deg * kPi / 180;
    for (double v_ul : {0.01, 0.5, 5.0, 50.0}) {
      const double v = v_ul * 1e-9;
      const Cap c = cap_from_volume(v, theta);
      EXPECT_NEAR(c.height_m, c.base_radius_m * std::tan(theta / 2), 1e-15);
      EXPECT_NEAR(cap_volume_m3(c.base_radius_m, theta) / v, 1.0, 1e-12) << deg << " " << v_ul;
    }
  }
}

}  // namespace
}  // namespace rivulet::sim
