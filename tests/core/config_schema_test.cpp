// Tests of resolving configs against a schema: typed values and defaults, animated values, list
// items, and the exact error texts users see (unknown keys with suggestions, ranges, types).
#include <array>
#include <stdexcept>

#include <oneapi/tbb/parallel_for.h>

#include <gtest/gtest.h>

#include "config_test_util.h"

namespace rivulet::core {
namespace {

using namespace rivulet::core::test;

TEST(ConfigSchema, TypedValuesAndDefaults) {
  const ResolvedConfig c = resolve(
      "pane:\n"
      "  tilt_deg: 75.5\n"
      "  drops_side: near\n"
      "seed: 42\n"
      "vdb: {enabled: yes}\n");
  EXPECT_DOUBLE_EQ(c.number("pane.tilt_deg"), 75.5);
  EXPECT_EQ(c.string("pane.drops_side"), "near");
  EXPECT_EQ(c.integer("seed"), 42);
  EXPECT_TRUE(c.boolean("vdb.enabled"));
  EXPECT_DOUBLE_EQ(c.number("pane.glass_thickness_mm"), 5.0);  // default
  EXPECT_DOUBLE_EQ(c.number("air.humidity"), 0.5);
  EXPECT_EQ(c.vec2("pane.size_m"), (std::pair{1.0, 0.8}));
  EXPECT_FALSE(c.has("surface.affinity_map"));
  EXPECT_TRUE(c.list("drops").empty());
}

TEST(ConfigSchema, AnimatedNumberAndKeys) {
  const ResolvedConfig c = resolve("rain:\n  rate_mm_h: [[1, 2], [11, 12]]\n");
  const Animated rate = c.animated("rain.rate_mm_h");
  EXPECT_DOUBLE_EQ(rate.at(1), 2);
  EXPECT_DOUBLE_EQ(rate.at(6), 7);  // halfway: (2 + 12) / 2
  EXPECT_DOUBLE_EQ(rate.at(100), 12);
  const ResolvedConfig constant = resolve("rain: {rate_mm_h: 3}\n");
  EXPECT_TRUE(constant.animated("rain.rate_mm_h").is_constant());
  EXPECT_DOUBLE_EQ(constant.animated("rain.rate_mm_h").at(50), 3);
}

TEST(ConfigSchema, AnimatedVec2ConstantAndKeys) {
  const ResolvedConfig constant = resolve("wind: {velocity_m_s: [1.5, -2]}\n");
  EXPECT_EQ(constant.animated_vec2("wind.velocity_m_s").at(7), (std::array<double, 2>{1.5, -2}));
  const ResolvedConfig keyed = resolve("wind: {velocity_m_s: [[0, [0, 0]], [10, [4, -2]]]}\n");
  EXPECT_EQ(keyed.animated_vec2("wind.velocity_m_s").at(5), (std::array<double, 2>{2, -1}));
}

TEST(ConfigSchema, ListItems) {
  const ResolvedConfig c = resolve(
      "drops:\n"
      "  - {volume_ul: 3, position_m: [0.1, 0.2]}\n"
      "  - {}\n");
  const auto drops = c.list("drops");
  ASSERT_EQ(drops.size(), 2u);
  EXPECT_DOUBLE_EQ(drops[0].number("volume_ul"), 3);
  EXPECT_EQ(drops[0].vec2("position_m"), (std::pair{0.1, 0.2}));
  EXPECT_DOUBLE_EQ(drops[1].number("volume_ul"), 10);  // item default
  EXPECT_FALSE(drops[1].has("position_m"));
}

TEST(ConfigErrors, UnknownKeySuggestsNearest) {
  EXPECT_EQ(error_of("pane:\n  tilt_deg: 80\nsurface:\n  recieving_deg: 40\n"),
            "c.yaml:4:3: unknown key 'surface.recieving_deg'; did you mean "
            "'surface.receding_deg'?");
  // The last component alone matches a key under another group.
  EXPECT_EQ(error_of("pane:\n  receding_deg: 40\n"),
            "c.yaml:2:3: unknown key 'pane.receding_deg'; did you mean 'surface.receding_deg'?");
  // A missing unit suffix.
  EXPECT_EQ(error_of("pane: {tilt: 40}\n"),
            "c.yaml:1:8: unknown key 'pane.tilt'; did you mean 'pane.tilt_deg'?");
  // A misspelt group.
  EXPECT_EQ(error_of("surfce:\n  receding_deg: 40\n"),
            "c.yaml:1:1: unknown key 'surfce'; did you mean 'surface'?");
}

TEST(ConfigErrors, UnknownKeyFarFromAnyListsTheValidOnes) {
  EXPECT_EQ(error_of("air:\n  zzzzzzzzzz: 1\n"),
            "c.yaml:2:3: unknown key 'air.zzzzzzzzzz' (valid keys in 'air': humidity)");
}

TEST(ConfigErrors, OutOfRange) {
  EXPECT_EQ(error_of("pane:\n  tilt_deg: 200\n"),
            "c.yaml:2:13: pane.tilt_deg = 200 is out of range [0, 180]");
  EXPECT_EQ(error_of("air: {humidity: 1.5}\n"),
            "c.yaml:1:17: air.humidity = 1.5 is out of range [0, 1]");
  EXPECT_EQ(error_of("seed: -3\n"), "c.yaml:1:7: seed = -3 is out of range [0, 1000000]");
  EXPECT_EQ(error_of("rain:\n  rate_mm_h: [[1, 5], [10, -2]]\n"),
            "c.yaml:2:28: rain.rate_mm_h at frame 10 = -2 is out of range [0, 500]");
  EXPECT_EQ(error_of("pane: {size_m: [2, 0]}\n"),
            "c.yaml:1:20: pane.size_m[1] = 0 is out of range [0.001, 100]");
}

TEST(ConfigErrors, WrongType) {
  EXPECT_EQ(error_of("pane:\n  tilt_deg: abc\n"),
            "c.yaml:2:13: pane.tilt_deg: expected a number, got 'abc'");
  EXPECT_EQ(error_of("pane:\n  tilt_deg: 1.5rad\n"),
            "c.yaml:2:13: pane.tilt_deg: expected a number, got '1.5rad'");
  EXPECT_EQ(error_of("pane:\n  tilt_deg: .inf\n"),
            "c.yaml:2:13: pane.tilt_deg: expected a number, got '.inf'");
  EXPECT_EQ(error_of("pane:\n  tilt_deg: [1, 2]\n"),
            "c.yaml:2:13: pane.tilt_deg: expected a number, got a list");
  EXPECT_EQ(error_of("seed: 2.5\n"), "c.yaml:1:7: seed: expected an integer, got '2.5'");
  EXPECT_EQ(error_of("vdb: {enabled: maybe}\n"),
            "c.yaml:1:16: vdb.enabled: expected true or false, got 'maybe'");
  EXPECT_EQ(error_of("pane: 5\n"), "c.yaml:1:7: pane: expected a map of keys, got '5'");
  EXPECT_EQ(error_of("pane: {tilt_deg: }\n"),
            "c.yaml:1:18: pane.tilt_deg: expected a number, got nothing");
  EXPECT_EQ(error_of("rain: {rate_mm_h: [3, 4]}\n"),
            "c.yaml:1:20: rain.rate_mm_h: expected a number or a list of [frame, value] keys, "
            "got '3' as key 0");
  EXPECT_EQ(error_of("pane: {drops_side: nera}\n"),
            "c.yaml:1:20: pane.drops_side = 'nera' is not one of: far, near; did you mean "
            "'near'?");
}

TEST(ConfigErrors, AnimatedKeysMustIncrease) {
  EXPECT_EQ(error_of("rain: {rate_mm_h: [[10, 1], [5, 2]]}\n"),
            "c.yaml:1:30: rain.rate_mm_h: key frames must increase, but frame 5 follows frame "
            "10");
}

TEST(ConfigErrors, ListItemKeys) {
  EXPECT_EQ(error_of("drops:\n  - {volume_ul: 1}\n  - {volume_ul: 2}\n  - {volume_ul: 0}\n"),
            "c.yaml:4:17: drops[2].volume_ul = 0 is out of range [0.01, 1000]");
  EXPECT_EQ(error_of("drops:\n  - {volum_ul: 1}\n"),
            "c.yaml:2:6: unknown key 'drops[0].volum_ul'; did you mean 'drops[0].volume_ul'?");
  EXPECT_EQ(error_of("drops:\n  - 5\n"), "c.yaml:2:5: drops[0]: expected a map of keys, got '5'");
}

TEST(ConfigSchema, IncludeCombinesModules) {
  Schema sim;
  sim.number("pane.tilt_deg", 90, 0, 180);
  Schema comp;
  comp.string("comp.mode", "refract", {"distort", "refract"})
      .list("drops", Schema().number("volume_ul", 1, 0, 10));
  Schema all;
  all.include(sim).include(comp);
  const ResolvedConfig c = all.resolve(Config::load_string(
      "pane: {tilt_deg: 45}\ncomp: {mode: distort}\ndrops: [{}]\n", "c.yaml", {}));
  EXPECT_DOUBLE_EQ(c.number("pane.tilt_deg"), 45);
  EXPECT_EQ(c.string("comp.mode"), "distort");
  EXPECT_DOUBLE_EQ(c.list("drops").at(0).number("volume_ul"), 1);
  EXPECT_THROW(all.include(sim), std::logic_error);
}

TEST(ConfigSchema, ProgrammingErrorsAreLogicErrors) {
  Schema s;
  s.number("pane.tilt_deg", 90, 0, 180);
  EXPECT_THROW(s.number("pane.tilt_deg", 1, 0, 2), std::logic_error);
  EXPECT_THROW(s.number("pane", 1, 0, 2), std::logic_error);
  EXPECT_THROW(s.number("pane.tilt_deg.x", 1, 0, 2), std::logic_error);
  EXPECT_THROW(s.number("air.humidity", 2, 0, 1), std::logic_error);  // default out of range
  const ResolvedConfig c = s.resolve(Config::load_string("", "c.yaml", {}));
  EXPECT_THROW(c.number("no.such.key"), std::logic_error);
  EXPECT_THROW(c.string("pane"), std::logic_error);
}

TEST(ConfigSchema, ConcurrentReadsGiveTheSameValues) {
  const ResolvedConfig c = resolve("pane: {tilt_deg: 33}\n");
  std::vector<double> seen(64);
  tbb::parallel_for(0, 64, [&](int i) {
    for (int k = 0; k < 200; ++k) seen[i] = c.number("pane.tilt_deg") + c.number("air.humidity");
  });
  for (const double v : seen) EXPECT_DOUBLE_EQ(v, 33.5);
}

}  // namespace
}  // namespace rivulet::core
