// Splitting (thesis Algorithm 4) and beading conserve volume and place the new drop behind.
#include "rivulet/sim/split.h"

#include <cmath>

#include <gtest/gtest.h>

namespace rivulet::sim {
namespace {

TEST(Split, HalvesAndPlacesTheOtherHalfBehind) {
  Droplet d;
  d.id = 3;
  d.x_m = 0.1;
  d.y_m = 0.1;
  d.vy_m_s = -0.05;
  d.volume_m3 = 40e-9;
  const double cap_k = 2.0;
  const Droplet other = split_in_two(d, cap_k, 9, 0.0);
  EXPECT_EQ(d.volume_m3, 20e-9);
  EXPECT_EQ(other.volume_m3, 20e-9);
  EXPECT_EQ(other.id, 9u);
  const double a = std::cbrt(cap_k * 20e-9);
  EXPECT_NEAR(other.y_m - d.y_m, 2.1 * a, 1e-15);  // behind = up the pane, discs apart
  EXPECT_EQ(other.vy_m_s, d.vy_m_s);               // momentum kept by both halves
}

TEST(Split, BeadIsAFractionLeftAtRest) {
  Droplet d;
  d.x_m = 0.1;
  d.y_m = 0.1;
  d.vx_m_s = 0.03;
  d.vy_m_s = -0.04;
  d.volume_m3 = 10e-9;
  d.moving = true;
  const Droplet bead = shed_bead(d, 0.05, 2.0, 4);
  EXPECT_NEAR(bead.volume_m3 + d.volume_m3, 10e-9, 1e-24);
  EXPECT_NEAR(bead.volume_m3, 0.5e-9, 1e-24);
  EXPECT_FALSE(bead.moving);
  EXPECT_LT(bead.x_m, d.x_m);  // opposite to the velocity (0.6, -0.8)
  EXPECT_GT(bead.y_m, d.y_m);
  EXPECT_NEAR((bead.y_m - d.y_m) / (d.x_m - bead.x_m), 0.8 / 0.6, 1e-9);
}

}  // namespace
}  // namespace rivulet::sim
