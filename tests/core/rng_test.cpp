// Tests of the counter-based RNG: a draw depends only on its key and index (not on the order or
// the threads computing it), distinct keys give distinct streams, and uniform()/normal() have
// the moments of their distributions.
#include "rivulet/core/rng.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <set>

#include <gtest/gtest.h>
#include <oneapi/tbb/parallel_for.h>

namespace rivulet::core {
namespace {

RngKey key_for(std::uint64_t id) {
  return RngKey{1234, 1001, 2, id, RngPurpose::Meander};
}

TEST(Rng, DrawsDoNotDependOnIterationOrder) {
  constexpr int kDrops = 2000;
  std::vector<double> forward(kDrops), shuffled(kDrops), parallel(kDrops);
  for (int id = 0; id < kDrops; ++id) forward[id] = Rng(key_for(id)).uniform();

  std::vector<int> order(kDrops);
  std::iota(order.begin(), order.end(), 0);
  std::shuffle(order.begin(), order.end(), std::mt19937(7));
  for (const int id : order) {
    Rng rng(key_for(id));
    rng.next_u64();  // an unrelated draw of another drop in between must not matter
    shuffled[id] = Rng(key_for(id)).uniform();
  }
  tbb::parallel_for(0, kDrops, [&](int id) { parallel[id] = Rng(key_for(id)).uniform(); });

  EXPECT_EQ(forward, shuffled);
  EXPECT_EQ(forward, parallel);
}

TEST(Rng, StreamIsTheIndexedDraws) {
  const RngKey key = key_for(5);
  Rng rng(key);
  for (std::uint64_t i = 0; i < 10; ++i) EXPECT_EQ(rng.next_u64(), random_u64(key, i));
  EXPECT_EQ(rng.counter(), 10u);
}

TEST(Rng, EveryKeyWordChangesTheStream) {
  const RngKey base{1, 10, 0, 3, RngPurpose::Emit};
  std::vector<RngKey> keys{base};
  keys.push_back({2, 10, 0, 3, RngPurpose::Emit});
  keys.push_back({1, 11, 0, 3, RngPurpose::Emit});
  keys.push_back({1, -10, 0, 3, RngPurpose::Emit});
  keys.push_back({1, 10, 1, 3, RngPurpose::Emit});
  keys.push_back({1, 10, 0, 4, RngPurpose::Emit});
  keys.push_back({1, 10, 0, 3, RngPurpose::DropSize});
  keys.push_back({1, 10, 0, 3, RngPurpose::Split});
  keys.push_back({0, 0, 0, 0, RngPurpose::User});
  std::set<std::uint64_t> first_draws;
  for (const auto& k : keys) first_draws.insert(random_u64(k, 0));
  EXPECT_EQ(first_draws.size(), keys.size());
  // Swapping the values of two key words is a different key too.
  EXPECT_NE(random_u64({1, 10, 0, 3, RngPurpose::Emit}),
            random_u64({3, 10, 0, 1, RngPurpose::Emit}));
}

TEST(Rng, DifferentPurposesAreUncorrelated) {
  constexpr int n = 20000;
  double sxy = 0, sx = 0, sy = 0, sxx = 0, syy = 0;
  for (int id = 0; id < n; ++id) {
    const double x = Rng({9, 0, 0, static_cast<std::uint64_t>(id), RngPurpose::Emit}).uniform();
    const double y = Rng({9, 0, 0, static_cast<std::uint64_t>(id), RngPurpose::DropSize}).uniform();
    sx += x, sy += y, sxy += x * y, sxx += x * x, syy += y * y;
  }
  const double cov = sxy / n - (sx / n) * (sy / n);
  const double r = cov / std::sqrt((sxx / n - sx * sx / n / n) * (syy / n - sy * sy / n / n));
  EXPECT_LT(std::abs(r), 0.03);  // 1/sqrt(n) = 0.007 is one standard error
}

TEST(Rng, UniformIsInUnitIntervalWithMeanHalf) {
  Rng rng({42, 0, 0, 0, RngPurpose::Noise});
  constexpr int n = 100000;
  double sum = 0, sum2 = 0;
  for (int i = 0; i < n; ++i) {
    const double u = rng.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
    sum2 += u * u;
  }
  // Standard error of the mean: sqrt(1/12 / n) = 0.00091; allow about 5 of them.
  EXPECT_NEAR(sum / n, 0.5, 0.005);
  EXPECT_NEAR(sum2 / n - (sum / n) * (sum / n), 1.0 / 12.0, 0.002);
}

TEST(Rng, UniformRangeAndNormalMoments) {
  Rng rng({7, 3, 1, 99, RngPurpose::Scatter});
  constexpr int n = 100000;
  double sum = 0, sum2 = 0;
  for (int i = 0; i < n; ++i) {
    const double u = rng.uniform(-2.0, 3.0);
    ASSERT_GE(u, -2.0);
    ASSERT_LT(u, 3.0);
    const double z = rng.normal();
    ASSERT_TRUE(std::isfinite(z));
    sum += z;
    sum2 += z * z;
  }
  EXPECT_NEAR(sum / n, 0.0, 0.02);   // standard error 0.0032
  EXPECT_NEAR(sum2 / n, 1.0, 0.03);  // standard error of the variance: sqrt(2/n) = 0.0045
}

}  // namespace
}  // namespace rivulet::core
