// Tests of animated values: linear between keys, held before the first and after the last,
// constants, and the error for keys out of order.
#include "rivulet/core/animated.h"

#include <gtest/gtest.h>

#include "rivulet/core/error.h"

namespace rivulet::core {
namespace {

TEST(Animated, LinearBetweenKeys) {
  const Animated a({{0, 0}, {10, 100}, {20, 40}});
  EXPECT_DOUBLE_EQ(a.at(0), 0);
  EXPECT_DOUBLE_EQ(a.at(2.5), 25);
  EXPECT_DOUBLE_EQ(a.at(10), 100);
  EXPECT_DOUBLE_EQ(a.at(15), 70);  // halfway from 100 to 40
  EXPECT_DOUBLE_EQ(a.at(20), 40);
  EXPECT_FALSE(a.is_constant());
}

TEST(Animated, HeldOutsideTheKeys) {
  const Animated a({{1001, 2}, {1011, 7}});
  EXPECT_DOUBLE_EQ(a.at(-50), 2);
  EXPECT_DOUBLE_EQ(a.at(1000), 2);
  EXPECT_DOUBLE_EQ(a.at(1012), 7);
  EXPECT_DOUBLE_EQ(a.at(1e9), 7);
}

TEST(Animated, ConstantAndSingleKey) {
  const Animated c(3.5);
  EXPECT_TRUE(c.is_constant());
  EXPECT_DOUBLE_EQ(c.at(-7), 3.5);
  EXPECT_DOUBLE_EQ(c.at(1e6), 3.5);
  EXPECT_DOUBLE_EQ(Animated({{5, 9}}).at(0), 9);
  EXPECT_DOUBLE_EQ(Animated().at(12), 0);
}

TEST(Animated, KeysOutOfOrderAreAnError) {
  try {
    Animated({{10, 1}, {5, 2}});
    FAIL() << "no error";
  } catch (const ValueError& e) {
    EXPECT_STREQ(e.what(),
                 "animated keys must have increasing frames, but frame 5 follows frame 10");
  }
  EXPECT_THROW(Animated({{1, 1}, {1, 2}}), ValueError);
  EXPECT_THROW(Animated(std::vector<std::pair<double, double>>{}), ValueError);
}

TEST(AnimatedVec2, ComponentsInterpolateTogether) {
  const AnimatedVec2 v(Animated({{0, 0}, {10, 4}}), Animated({{0, 2}, {10, -2}}));
  EXPECT_EQ(v.at(5), (std::array<double, 2>{2, 0}));
  EXPECT_EQ(v.at(20), (std::array<double, 2>{4, -2}));
  EXPECT_EQ(AnimatedVec2(1, 2).at(99), (std::array<double, 2>{1, 2}));
}

}  // namespace
}  // namespace rivulet::core
