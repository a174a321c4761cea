// Tests of the uniform-grid drop index against a brute-force search.
#include "rivulet/field/drop_index.h"

#include <algorithm>
#include <random>

#include <gtest/gtest.h>

namespace rivulet::field {
namespace {

TEST(DropIndex, FindsEveryDiscContainingAPoint) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> pos(0.0, 1.0), rad(0.0005, 0.02);
  std::vector<Disc> discs(3000);
  for (Disc& d : discs) d = {pos(rng), pos(rng) * 0.5, rad(rng)};
  discs[10].radius_m = 0.2;  // one big drop spanning many cells
  const DropIndex index(discs);
  ASSERT_FALSE(index.empty());
  for (int n = 0; n < 2000; ++n) {
    const double x = pos(rng), y = pos(rng) * 0.5;
    const auto [b, e] = index.candidates(x, y);
    const std::vector<std::uint32_t> got(b, e);
    EXPECT_TRUE(std::is_sorted(got.begin(), got.end()));
    for (std::uint32_t k = 0; k < discs.size(); ++k) {
      const double dx = x - discs[k].x_m, dy = y - discs[k].y_m;
      if (dx * dx + dy * dy < discs[k].radius_m * discs[k].radius_m) {
        ASSERT_TRUE(std::binary_search(got.begin(), got.end(), k)) << "disc " << k << " missed";
      }
    }
  }
}

TEST(DropIndex, LeavesOutEmptyAndInvalidDiscs) {
  const std::vector<Disc> discs = {{0.5, 0.5, 0.0}, {0.1, 0.1, 0.05}, {NAN, 0.2, 0.01}};
  const DropIndex index(discs);
  EXPECT_DOUBLE_EQ(index.min_x_m(), 0.05);
  EXPECT_DOUBLE_EQ(index.max_y_m(), 0.15);
  const auto [b, e] = index.candidates(0.1, 0.1);
  ASSERT_EQ(e - b, 1);
  EXPECT_EQ(*b, 1u);
  const auto [b2, e2] = index.candidates(0.5, 0.5);
  EXPECT_EQ(b2, e2);
}

TEST(DropIndex, EmptyIndexHasNoCandidates) {
  const DropIndex index(std::vector<Disc>{});
  EXPECT_TRUE(index.empty());
  const auto [b, e] = index.candidates(0, 0);
  EXPECT_EQ(b, e);
}

}  // namespace
}  // namespace rivulet::field
