// Kaneda's remaining mass (thesis 9.2): three branches, continuous, never above the drop mass.
#include "rivulet/sim/remaining_mass.h"

#include <gtest/gtest.h>

namespace rivulet::sim {
namespace {

const KanedaParams kP{/*m_min*/ 1.0, /*m_max*/ 3.0, /*w2*/ 0.5};

TEST(RemainingMass, SmallDropIsLeftWhole) {
  // f = 2: f m_min = 2; m = 1.5 < 2, so m' = m
  EXPECT_DOUBLE_EQ(remaining_mass_kg(1.5, 2.0, kP), 1.5);
}

TEST(RemainingMass, MiddleBranchIsLinear) {
  // f = 1.5: m' = w2 f (m - f m_min) + f m_min = 0.5*1.5*(4 - 1.5) + 1.5 = 3.375
  EXPECT_DOUBLE_EQ(remaining_mass_kg(4.0, 1.5, kP), 3.375);
  // f = 1: m' = 0.5*(3 - 1) + 1 = 2
  EXPECT_DOUBLE_EQ(remaining_mass_kg(3.0, 1.0, kP), 2.0);
}

TEST(RemainingMass, LargeDropLeavesFMmax) {
  // f = 1: above 1 + 2/0.5 = 5 the drop leaves f m_max = 3
  EXPECT_DOUBLE_EQ(remaining_mass_kg(10.0, 1.0, kP), 3.0);
  EXPECT_DOUBLE_EQ(remaining_mass_kg(100.0, 0.5, kP), 1.5);
}

TEST(RemainingMass, ContinuousAtTheBranchEnds) {
  const double upper = 1.0 + (3.0 - 1.0) / 0.5;
  EXPECT_NEAR(remaining_mass_kg(upper, 1.0, kP), 3.0, 1e-12);
  EXPECT_NEAR(remaining_mass_kg(upper + 1e-9, 1.0, kP), 3.0, 1e-12);
  EXPECT_NEAR(remaining_mass_kg(1.0, 1.0, kP), 1.0, 1e-12);
}

TEST(RemainingMass, NeverMoreThanTheDrop) {
  const KanedaParams steep{1.0, 3.0, 1.0};
  for (double m = 0.1; m < 20; m += 0.1) {
    EXPECT_LE(remaining_mass_kg(m, 3.0, steep), m);
  }
}

}  // namespace
}  // namespace rivulet::sim
