// Meandering: thesis Algorithm 2, cases A, B and C.
#include "rivulet/sim/meander.h"

#include <gtest/gtest.h>

namespace rivulet::sim {
namespace {

constexpr double kVertical = 3.14159265358979323846 / 2;

MeanderCells cells(std::array<double, 3> film, std::array<double, 3> affinity = {1, 1, 1}) {
  MeanderCells c;
  c.film_m = film;
  c.affinity = affinity;
  return c;
}

TEST(Meander, CaseAGoesToTheOnlyWetCell) {
  EXPECT_EQ(choose_meander(cells({1e-6, 0, 0}), kVertical), -1);
  EXPECT_EQ(choose_meander(cells({0, 1e-6, 0}), kVertical), 0);
  EXPECT_EQ(choose_meander(cells({0, 0, 1e-6}, {1, 9, 1}), kVertical), 1);  // wet beats affinity
}

TEST(Meander, CaseBPrefersStraightDownThenMoreWater) {
  EXPECT_EQ(choose_meander(cells({5e-6, 1e-6, 5e-6}), kVertical), 0);
  EXPECT_EQ(choose_meander(cells({2e-6, 0, 5e-6}), kVertical), 1);
  EXPECT_EQ(choose_meander(cells({7e-6, 0, 5e-6}), kVertical), -1);
}

TEST(Meander, CaseCFollowsTheDecisionFactors) {
  // w1 = 1 down, 0.975 sideways at 90 deg: side wins only with 1/0.975 more affinity
  EXPECT_EQ(choose_meander(cells({0, 0, 0}, {1.0, 1.0, 1.0}), kVertical), 0);
  EXPECT_EQ(choose_meander(cells({0, 0, 0}, {1.02, 1.0, 1.0}), kVertical), 0);
  EXPECT_EQ(choose_meander(cells({0, 0, 0}, {1.03, 1.0, 1.0}), kVertical), -1);
  EXPECT_EQ(choose_meander(cells({0, 0, 0}, {1.0, 1.0, 1.5}), kVertical), 1);
  EXPECT_DOUBLE_EQ(meander_w1(kVertical, -1), 0.975);
  EXPECT_DOUBLE_EQ(meander_w1(0.0, 1), 1.0);
}

TEST(Meander, FilmBelowTheThresholdIsDry) {
  EXPECT_EQ(choose_meander(cells({kWetFilm_m / 2, 0, 0}, {1, 1, 2}), kVertical), 1);
}

TEST(Meander, CellsBeyondTheEdgeAreNeverChosen) {
  MeanderCells c = cells({0, 0, 0}, {5, 1, 1});
  c.exists[0] = false;
  EXPECT_EQ(choose_meander(c, kVertical), 0);
}

}  // namespace
}  // namespace rivulet::sim
