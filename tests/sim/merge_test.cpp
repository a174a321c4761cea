// Merging (thesis Algorithm 1) conserves mass and momentum; the grid hash finds touching drops.
#include "rivulet/sim/merge.h"

#include <gtest/gtest.h>

namespace rivulet::sim {
namespace {

Droplet drop(std::uint64_t id, double x, double y, double v_ul, double vx, double vy) {
  Droplet d;
  d.id = id;
  d.x_m = x;
  d.y_m = y;
  d.volume_m3 = v_ul * 1e-9;
  d.vx_m_s = vx;
  d.vy_m_s = vy;
  d.moving = vx != 0 || vy != 0;
  return d;
}

TEST(Merge, PairConservesMassAndMomentumExactly) {
  Droplet a = drop(1, 0.010, 0.020, 3.0, 0.0, -0.02);
  const Droplet b = drop(2, 0.012, 0.020, 1.0, 0.04, 0.0);
  const double p_x = a.volume_m3 * a.vx_m_s + b.volume_m3 * b.vx_m_s;
  const double p_y = a.volume_m3 * a.vy_m_s + b.volume_m3 * b.vy_m_s;
  const double volume = a.volume_m3 + b.volume_m3;
  merge_pair(a, b);
  EXPECT_EQ(a.volume_m3, volume);
  EXPECT_DOUBLE_EQ(a.volume_m3 * a.vx_m_s, p_x);
  EXPECT_DOUBLE_EQ(a.volume_m3 * a.vy_m_s, p_y);
  // by hand: centre (3*0.010 + 1*0.012)/4 = 0.0105; v = (0.01, -0.015)
  EXPECT_NEAR(a.x_m, 0.0105, 1e-15);
  EXPECT_NEAR(a.vx_m_s, 0.01, 1e-15);
  EXPECT_NEAR(a.vy_m_s, -0.015, 1e-15);
  EXPECT_EQ(a.id, 1u);
  EXPECT_TRUE(a.moving);
}

TEST(Merge, LargerKeepsItsId) {
  Droplet small = drop(5, 0, 0, 1.0, 0, 0);
  merge_pair(small, drop(9, 0, 0, 2.0, 0, 0));
  EXPECT_EQ(small.id, 9u);
}

TEST(Merge, GridMergesOnlyOverlappingDiscs) {
  std::vector<Droplet> drops = {drop(1, 0.010, 0.010, 4, 0, 0), drop(2, 0.0125, 0.010, 2, 0, 0),
                                drop(3, 0.030, 0.010, 2, 0, 0), drop(4, 0.0331, 0.010, 2, 0, 0)};
  std::vector<double> radius = {1.5e-3, 1.5e-3, 1.5e-3, 1.5e-3};  // 1 & 2 overlap (2.5 < 3)
  std::vector<std::uint8_t> active(4, 1), alive(4, 1);
  MergeGrid grid;
  EXPECT_EQ(grid.merge(drops, radius, active, alive, 0.05, 0.05), 1u);
  EXPECT_EQ(alive, (std::vector<std::uint8_t>{1, 0, 1, 1}));  // 3 & 4: 3.1 mm apart, no contact
  EXPECT_NEAR(drops[0].volume_m3, 6e-9, 1e-21);
  EXPECT_NEAR(drops[0].x_m, (4 * 0.010 + 2 * 0.0125) / 6, 1e-15);
}

TEST(Merge, ChainsMergeIntoTheLargest) {
  std::vector<Droplet> drops = {drop(1, 0.010, 0.01, 1, 0, 0), drop(2, 0.012, 0.01, 5, 0, 0),
                                drop(3, 0.014, 0.01, 1, 0, 0)};
  std::vector<double> radius(3, 1.2e-3);
  std::vector<std::uint8_t> active(3, 1), alive(3, 1);
  MergeGrid grid;
  EXPECT_EQ(grid.merge(drops, radius, active, alive, 0.05, 0.05), 2u);
  EXPECT_EQ(alive, (std::vector<std::uint8_t>{0, 1, 0}));
  EXPECT_EQ(drops[1].id, 2u);
  EXPECT_NEAR(drops[1].volume_m3, 7e-9, 1e-21);
  EXPECT_NEAR(drops[1].x_m, 0.012, 1e-15);
}

TEST(Merge, RestingPairsAreNotChecked) {
  // Two resting drops touching: neither active, so no merge is looked for.
  std::vector<Droplet> drops = {drop(1, 0.010, 0.01, 1, 0, 0), drop(2, 0.011, 0.01, 1, 0, 0)};
  std::vector<double> radius(2, 1e-3);
  std::vector<std::uint8_t> active(2, 0), alive(2, 1);
  MergeGrid grid;
  EXPECT_EQ(grid.merge(drops, radius, active, alive, 0.05, 0.05), 0u);
}

// The grid hash finds exactly the groups an all-pairs search (the thesis's O(N^2) loop) finds,
// on a few thousand scattered drops of mixed sizes, some active, some resting, some dead.
TEST(Merge, GridAgreesWithAllPairsOnScatteredDrops) {
  const std::size_t n = 3000;
  std::vector<Droplet> drops;
  std::vector<double> radius;
  std::vector<std::uint8_t> active, alive;
  std::uint64_t state = 12345;
  auto uniform = [&] {  // a small LCG: any fixed sequence will do
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<double>(state >> 11) / 9007199254740992.0;
  };
  for (std::size_t i = 0; i < n; ++i) {
    drops.push_back(drop(i + 1, 0.2 * uniform(), 0.1 * uniform(), 0.5 + 9 * uniform(), 0, 0));
    radius.push_back(0.4e-3 + 1.6e-3 * uniform());
    active.push_back(uniform() < 0.3);
    alive.push_back(uniform() < 0.95);
  }
  // Reference: components of the overlap graph over pairs with an active member.
  std::vector<std::size_t> parent(n);
  for (std::size_t i = 0; i < n; ++i) parent[i] = i;
  auto root_of = [&](std::size_t i) {
    while (parent[i] != i) i = parent[i];
    return i;
  };
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      if (!alive[i] || !alive[j] || (!active[i] && !active[j])) continue;
      const double dx = drops[i].x_m - drops[j].x_m, dy = drops[i].y_m - drops[j].y_m;
      const double reach = radius[i] + radius[j];
      if (dx * dx + dy * dy < reach * reach) parent[root_of(j)] = root_of(i);
    }
  }
  std::vector<double> group_volume(n, 0.0);
  std::vector<std::size_t> group_size(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    if (!alive[i]) continue;
    group_volume[root_of(i)] += drops[i].volume_m3;
    ++group_size[root_of(i)];
  }
  std::size_t expected_merged = 0, groups = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (group_size[i] > 0) expected_merged += group_size[i] - 1, ++groups;
  }
  ASSERT_GT(expected_merged, 50u);  // the scene does merge

  const std::vector<Droplet> before = drops;
  const std::vector<std::uint8_t> alive_before = alive;
  MergeGrid grid;
  EXPECT_EQ(grid.merge(drops, radius, active, alive, 0.2, 0.1), expected_merged);
  std::size_t survivors = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (!alive[i]) continue;
    ++survivors;
    const std::size_t r = root_of(i);
    EXPECT_NEAR(drops[i].volume_m3, group_volume[r], 1e-18) << "drop " << i;
    // the survivor is the group's largest member
    for (std::size_t j = 0; j < n; ++j) {
      if (j != i && alive_before[j] && before[j].volume_m3 > before[i].volume_m3 &&
          root_of(j) == r) {
        ADD_FAILURE() << "drop " << i << " survived but " << j << " is larger";
      }
    }
  }
  EXPECT_EQ(survivors, groups);
}

// 20k drops at one point (as a scripted scene or a stuck emitter makes them) merge into one, with
// buffers linear in the number of drops (all touching pairs stored would be 200 M pairs).
TEST(Merge, CoincidentDropsMergeIntoOneInLinearMemory) {
  const std::size_t n = 20000;
  std::vector<Droplet> drops;
  for (std::size_t i = 0; i < n; ++i) drops.push_back(drop(i + 1, 0.02, 0.03, 1, 0, 0));
  drops[7].volume_m3 = 2e-9;                            // the largest keeps its id
  drops.push_back(drop(n + 1, 0.0215, 0.03, 1, 0, 0));  // touches them: 1.5 mm < 2 mm
  drops.push_back(drop(n + 2, 0.0300, 0.03, 1, 0, 0));  // does not
  std::vector<double> radius(drops.size(), 1e-3);
  std::vector<std::uint8_t> active(drops.size(), 1), alive(drops.size(), 1);
  MergeGrid grid;
  EXPECT_EQ(grid.merge(drops, radius, active, alive, 0.05, 0.05), n);
  EXPECT_EQ(alive[7], 1);
  EXPECT_EQ(alive[n], 0);      // the touching neighbour joined
  EXPECT_EQ(alive[n + 1], 1);  // the far one did not
  EXPECT_EQ(drops[7].id, 8u);
  EXPECT_NEAR(drops[7].volume_m3, (n + 2) * 1e-9, 1e-15);
  EXPECT_NEAR(drops[7].x_m, (n * 0.02 + 0.02 + 0.0215) / (n + 2), 1e-12);
  EXPECT_LT(grid.scratch_bytes(), 64 * drops.size());
}

// Folding drops at one point keeps the rule that two resting drops are not checked: a resting
// neighbour that touches only a resting member of a crowded point is left for the next pass.
TEST(Merge, FoldedPointsKeepTheActiveRule) {
  std::vector<Droplet> drops;
  for (int i = 0; i < 20; ++i) drops.push_back(drop(i + 1, 0.02, 0.03, 1, 0, 0));
  drops.push_back(drop(21, 0.0235, 0.03, 1, 0, 0));  // 3.5 mm away
  std::vector<double> radius(drops.size(), 1e-3);
  radius[3] = 3e-3;  // a resting member reaching it (3 + 1 > 3.5)
  std::vector<std::uint8_t> active(drops.size(), 0), alive(drops.size(), 1);
  active[5] = 1;  // the one active member reaches 1 + 1 < 3.5: no contact with drop 21
  MergeGrid grid;
  EXPECT_EQ(grid.merge(drops, radius, active, alive, 0.05, 0.05), 19u);
  EXPECT_EQ(alive[20], 1);
  active[20] = 1;  // once it moves, it touches the merged drop's reach
  radius[0] = 3e-3;
  EXPECT_EQ(grid.merge(drops, radius, active, alive, 0.05, 0.05), 1u);
  EXPECT_EQ(alive[20], 0);
}

}  // namespace
}  // namespace rivulet::sim
