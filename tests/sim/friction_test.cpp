// Implicit contact-line friction (Li et al. 2023): stable for any dt, exact terminal speed.
#include "rivulet/sim/friction.h"

#include <cmath>

#include <gtest/gtest.h>

#include "rivulet/sim/cap.h"

namespace rivulet::sim {
namespace {

TEST(Friction, SmallDropAtLargestBetaIsStableWithALargeStep) {
  // 0.5 uL at 45 deg, beta = 200: time constant m / (beta w eta) ~ 1.4 ms, dt = 1/24 s.
  const double volume = 0.5e-9, m = 998.2 * volume;
  const Cap cap = cap_from_volume(volume, 3.14159265358979323846 / 4);
  const double c = contact_line_damping_kg_s(200, 2 * cap.base_radius_m);
  EXPECT_LT(m / c, 1.0 / 24 / 10);
  const double force = m * 9.80665, f0 = 0.2 * force;
  const double terminal = (force - f0) / c;
  Vec2 v{0, 0};
  double last = 0;
  for (int k = 0; k < 50; ++k) {
    const FrictionStep s = implicit_friction_step(v, {0, -force}, m, c, f0, 1.0 / 24);
    ASSERT_FALSE(s.stopped);
    v = s.velocity_m_s;
    const double speed = -v.y;
    EXPECT_TRUE(std::isfinite(speed));
    EXPECT_GE(speed, last - 1e-15);            // monotone, no overshoot or oscillation
    EXPECT_LE(speed, terminal * (1 + 1e-12));  // never past the terminal speed
    last = speed;
  }
  EXPECT_NEAR(last, terminal, terminal * 1e-9);
}

TEST(Friction, HysteresisStopsButNeverReverses) {
  // Driving force below F0: a sliding drop comes to rest and stays there.
  const FrictionStep s = implicit_friction_step({0, -0.01}, {0, -1e-5}, 1e-6, 1e-4, 2e-5, 0.05);
  EXPECT_TRUE(s.stopped);
  EXPECT_EQ(s.velocity_m_s.x, 0.0);
  EXPECT_EQ(s.velocity_m_s.y, 0.0);
}

TEST(Friction, OneStepByHand) {
  // v' = (m v + dt F) / (m + c dt), then |v'| reduced by dt F0 / (m + c dt)
  const FrictionStep s = implicit_friction_step({0.1, 0}, {2e-5, 0}, 1e-5, 1e-4, 5e-6, 0.01);
  const double denom = 1e-5 + 1e-6;
  EXPECT_NEAR(s.velocity_m_s.x, (1e-6 + 2e-7) / denom - 5e-8 / denom, 1e-15);
}

}  // namespace
}  // namespace rivulet::sim
