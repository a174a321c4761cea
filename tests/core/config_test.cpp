// Tests of config loading, --set overrides, extends presets, schema resolution and the exact
// error texts users see (unknown keys with suggestions, ranges, types, locations).
#include "rivulet/core/config.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "rivulet/core/error.h"

namespace rivulet::core {
namespace {

namespace fs = std::filesystem;

Schema test_schema() {
  Schema drop;
  drop.number("volume_ul", 10, 0.01, 1000).vec2("position_m", std::nullopt, -100, 100);
  Schema s;
  s.number("pane.tilt_deg", 90, 0, 180)
      .number("pane.glass_thickness_mm", 5, 0.1, 100)
      .number("surface.receding_deg", 20, 0, 180)
      .number("surface.advancing_deg", 40, 0, 180)
      .number("air.humidity", 0.5, 0, 1)
      .integer("seed", 1, 0, 1000000)
      .boolean("vdb.enabled", false)
      .string("pane.drops_side", "far", {"far", "near"})
      .optional_string("surface.affinity_map")
      .vec2("pane.size_m", std::pair{1.0, 0.8}, 0.001, 100)
      .animated("rain.rate_mm_h", 5, 0, 500)
      .animated_vec2("wind.velocity_m_s", std::pair{0.0, 0.0}, -50, 50)
      .list("drops", drop);
  return s;
}

ResolvedConfig resolve(const std::string& yaml) {
  return test_schema().resolve(Config::load_string(yaml, "c.yaml", {}));
}

// The message of the ConfigError that f() throws, or "no error".
template <class F>
std::string what_of(F&& f) {
  try {
    f();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "no error";
}

std::string error_of(const std::string& yaml) {
  return what_of([&] { resolve(yaml); });
}

// A temporary folder of YAML files, removed at the end.
class TempDir {
 public:
  TempDir() {
    path_ = fs::temp_directory_path() /
            ("rivulet-config-test-" + std::to_string(::getpid()) + "-" + std::to_string(count_++));
    fs::create_directories(path_);
  }
  ~TempDir() { fs::remove_all(path_); }
  std::string write(const std::string& name, const std::string& text) const {
    const fs::path p = path_ / name;
    fs::create_directories(p.parent_path());
    std::ofstream(p) << text;
    return p.string();
  }
  std::string str() const { return path_.string(); }

 private:
  fs::path path_;
  static inline int count_ = 0;
};

TEST(Config, TypedValuesAndDefaults) {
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

TEST(Config, AnimatedNumberAndKeys) {
  const ResolvedConfig c = resolve("rain:\n  rate_mm_h: [[1, 2], [11, 12]]\n");
  const Animated rate = c.animated("rain.rate_mm_h");
  EXPECT_DOUBLE_EQ(rate.at(1), 2);
  EXPECT_DOUBLE_EQ(rate.at(6), 7);  // halfway: (2 + 12) / 2
  EXPECT_DOUBLE_EQ(rate.at(100), 12);
  const ResolvedConfig constant = resolve("rain: {rate_mm_h: 3}\n");
  EXPECT_TRUE(constant.animated("rain.rate_mm_h").is_constant());
  EXPECT_DOUBLE_EQ(constant.animated("rain.rate_mm_h").at(50), 3);
}

TEST(Config, AnimatedVec2ConstantAndKeys) {
  const ResolvedConfig constant = resolve("wind: {velocity_m_s: [1.5, -2]}\n");
  EXPECT_EQ(constant.animated_vec2("wind.velocity_m_s").at(7), (std::array<double, 2>{1.5, -2}));
  const ResolvedConfig keyed = resolve("wind: {velocity_m_s: [[0, [0, 0]], [10, [4, -2]]]}\n");
  EXPECT_EQ(keyed.animated_vec2("wind.velocity_m_s").at(5), (std::array<double, 2>{2, -1}));
}

TEST(Config, ListItems) {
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

TEST(ConfigErrors, YamlSyntaxErrorHasLocation) {
  const std::string e = error_of("pane:\n  tilt_deg: [1, 2\n");
  EXPECT_EQ(e.rfind("c.yaml:", 0), 0u) << e;
  EXPECT_NE(e.find("end of sequence"), std::string::npos) << e;
}

TEST(ConfigErrors, TopLevelMustBeAMap) {
  EXPECT_EQ(error_of("- 1\n- 2\n"), "c.yaml:1:1: a config must be a map of keys, got a list");
}

TEST(ConfigSet, OverridesAndCreates) {
  Config config = Config::load_string("pane:\n  tilt_deg: 80\n", "c.yaml", {});
  config.apply_set("pane.tilt_deg=45");
  config.apply_set("surface.receding_deg=12.5");
  config.apply_set("wind.velocity_m_s=[[0, [1, 2]], [10, [3, 4]]]");
  config.apply_set("seed=7");
  const ResolvedConfig c = test_schema().resolve(config);
  EXPECT_DOUBLE_EQ(c.number("pane.tilt_deg"), 45);
  EXPECT_DOUBLE_EQ(c.number("surface.receding_deg"), 12.5);
  EXPECT_EQ(c.animated_vec2("wind.velocity_m_s").at(5), (std::array<double, 2>{2, 3}));
  EXPECT_EQ(c.integer("seed"), 7);
}

TEST(ConfigSet, ListItem) {
  Config config = Config::load_string("drops: [{volume_ul: 1}, {volume_ul: 2}]\n", "c.yaml", {});
  config.apply_set("drops[1].volume_ul=9");
  EXPECT_DOUBLE_EQ(test_schema().resolve(config).list("drops")[1].number("volume_ul"), 9);
  EXPECT_THROW(config.apply_set("drops[5].volume_ul=9"), ConfigError);
}

TEST(ConfigSet, Errors) {
  Config config = Config::load_string("seed: 3\n", "c.yaml", {});
  config.apply_set("pane.tilt_dg=5");
  EXPECT_EQ(what_of([&] { test_schema().resolve(config); }),
            "--set: unknown key 'pane.tilt_dg'; did you mean 'pane.tilt_deg'?");
  Config range = Config::load_string("", "c.yaml", {});
  range.apply_set("pane.tilt_deg=400");
  EXPECT_EQ(what_of([&] { test_schema().resolve(range); }),
            "--set: pane.tilt_deg = 400 is out of range [0, 180]");
  EXPECT_EQ(what_of([&] { config.apply_set("pane.tilt_deg"); }),
            "--set 'pane.tilt_deg': expected key=value, e.g. pane.tilt_deg=80");
  EXPECT_EQ(what_of([&] { config.apply_set("seed.x=1"); }),
            "--set 'seed.x=1': 'seed' is not a map (it holds '3')");
  EXPECT_THROW(config.apply_set("pane..x=1"), ConfigError);
  EXPECT_THROW(config.apply_set("pane.x=[1, 2"), ConfigError);
}

TEST(ConfigExtends, PresetByNameDeepMergeAndLocations) {
  TempDir dir;
  dir.write("presets/wet-base.yaml", "pane:\n  tilt_deg: 60\n  glass_thickness_mm: 4\nseed: 9\n");
  dir.write("presets/aged-window.yaml",
            "extends: wet-base\nsurface:\n  receding_deg: 200\npane:\n  tilt_deg: 70\n");
  const std::string shot = dir.write("shot.yaml", "extends: aged-window\npane:\n  tilt_deg: 85\n");
  const Config config = Config::load_file(shot, {dir.str() + "/presets"});
  EXPECT_EQ(config.location("pane.tilt_deg").str(), shot + ":3:13");
  EXPECT_EQ(config.location("pane.glass_thickness_mm").str(),
            dir.str() + "/presets/wet-base.yaml:3:23");
  // The out-of-range value sits in the middle preset, and the error says so.
  EXPECT_EQ(what_of([&] { test_schema().resolve(config); }),
            dir.str() +
                "/presets/aged-window.yaml:3:17: "
                "surface.receding_deg = 200 is out of range "
                "[0, 180]");
  Config fixed = config;
  fixed.apply_set("surface.receding_deg=25");
  const ResolvedConfig c = test_schema().resolve(fixed);
  EXPECT_DOUBLE_EQ(c.number("pane.tilt_deg"), 85);           // the extending file wins
  EXPECT_DOUBLE_EQ(c.number("pane.glass_thickness_mm"), 4);  // merged from the base
  EXPECT_EQ(c.integer("seed"), 9);
}

TEST(ConfigErrors, DuplicateKey) {
  EXPECT_EQ(what_of([] { Config::load_string("pane:\n  tilt_deg: 1\n  tilt_deg: 2\n", "c.yaml"); }),
            "c.yaml:3:3: duplicate key 'pane.tilt_deg' (first at c.yaml:2:3)");
}

TEST(ConfigExtends, PathsAreRelativeToTheFileThatSetThem) {
  TempDir dir;
  dir.write("presets/glass.yaml", "surface: {affinity_map: maps/smudge.exr}\n");
  const std::string shot = dir.write(
      "shots/a/shot.yaml", "extends: ../../presets/glass.yaml\nrain: {emit_mask: m.png}\n");
  Config config = Config::load_file(shot, {});
  EXPECT_EQ(config.path_from("surface.affinity_map", "maps/smudge.exr"),
            dir.str() + "/presets/maps/smudge.exr");
  EXPECT_EQ(config.path_from("rain.emit_mask", "m.png"), dir.str() + "/shots/a/m.png");
  EXPECT_EQ(config.path_from("rain.emit_mask", "/abs/m.png"), "/abs/m.png");
  config.apply_set("rain.emit_mask=other.png");
  EXPECT_EQ(config.path_from("rain.emit_mask", "other.png"), "other.png");  // the cwd's
}

TEST(ConfigExtends, RelativePathAndList) {
  TempDir dir;
  dir.write("looks/a.yaml", "pane: {tilt_deg: 10}\nseed: 1\n");
  dir.write("looks/b.yaml", "seed: 2\n");
  const std::string shot = dir.write("shot.yaml", "extends: [looks/a.yaml, looks/b.yaml]\n");
  const ResolvedConfig c = test_schema().resolve(Config::load_file(shot, {}));
  EXPECT_DOUBLE_EQ(c.number("pane.tilt_deg"), 10);
  EXPECT_EQ(c.integer("seed"), 2);  // later presets win over earlier ones
}

TEST(ConfigExtends, CycleIsAnError) {
  TempDir dir;
  dir.write("a.yaml", "extends: b.yaml\n");
  dir.write("b.yaml", "extends: a.yaml\n");
  EXPECT_EQ(what_of([&] { Config::load_file(dir.str() + "/a.yaml", {}); }),
            dir.str() + "/b.yaml:1:10: extends cycle: a.yaml -> b.yaml -> a.yaml");
}

TEST(ConfigExtends, MissingPresetSuggestsNearest) {
  TempDir dir;
  dir.write("presets/aged-window.yaml", "seed: 1\n");
  EXPECT_EQ(what_of([&] {
              Config::load_string("extends: aged-windw\n", "c.yaml", {dir.str() + "/presets"});
            }),
            "c.yaml:1:10: extends: no preset named 'aged-windw'; did you mean 'aged-window'? "
            "(looked for aged-windw.yaml in: " +
                dir.str() + "/presets)");
}

TEST(ConfigLoad, MissingFileIsAnError) {
  EXPECT_THROW(Config::load_file("/nonexistent/rivulet/x.yaml", {}), ConfigError);
}

TEST(ConfigLoad, PresetDirsFromEnvironmentComeFirst) {
  ::setenv("RIVULET_PRESETS", "/a:/b", 1);
  const auto dirs = Config::default_preset_dirs();
  ::unsetenv("RIVULET_PRESETS");
  ASSERT_GE(dirs.size(), 3u);
  EXPECT_EQ(dirs[0], "/a");
  EXPECT_EQ(dirs[1], "/b");
  EXPECT_EQ(dirs[2], std::string(RIVULET_SOURCE_DIR) + "/config/presets");
}

TEST(ResolvedConfigText, SortedWithDefaultsAndRoundTrips) {
  const ResolvedConfig c = resolve(
      "seed: 3\nrain: {rate_mm_h: [[1, 0.1], [5, 2]]}\n"
      "drops: [{volume_ul: 2.5}]\nsurface: {affinity_map: \"null\"}\n");
  const std::string text = c.to_yaml();
  EXPECT_EQ(text,
            "air:\n"
            "  humidity: 0.5\n"
            "drops:\n"
            "  - volume_ul: 2.5\n"
            "pane:\n"
            "  drops_side: far\n"
            "  glass_thickness_mm: 5\n"
            "  size_m: [1, 0.8]\n"
            "  tilt_deg: 90\n"
            "rain:\n"
            "  rate_mm_h: [[1, 0.1], [5, 2]]\n"
            "seed: 3\n"
            "surface:\n"
            "  advancing_deg: 40\n"
            "  affinity_map: \"null\"\n"
            "  receding_deg: 20\n"
            "vdb:\n"
            "  enabled: false\n"
            "wind:\n"
            "  velocity_m_s: [0, 0]\n");
  const ResolvedConfig again = test_schema().resolve(Config::load_string(text, "again", {}));
  EXPECT_EQ(again.to_yaml(), text);
  EXPECT_EQ(again.string("surface.affinity_map"), "null");
  EXPECT_EQ(again.hash(), c.hash());
}

TEST(ResolvedConfigText, HashIsFnv1a64OfTheText) {
  const ResolvedConfig c = resolve("seed: 3\n");
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (const unsigned char ch : c.to_yaml()) h = (h ^ ch) * 0x100000001b3ull;
  char expected[17];
  std::snprintf(expected, sizeof expected, "%016llx", static_cast<unsigned long long>(h));
  EXPECT_EQ(c.hash(), expected);
  EXPECT_EQ(c.hash().size(), 16u);
  EXPECT_NE(resolve("seed: 4\n").hash(), c.hash());
  // The same values written differently resolve to the same text and hash.
  EXPECT_EQ(resolve("seed: 3\npane: {tilt_deg: 9.0e1}\n").hash(), c.hash());
}

TEST(EditDistance, Levenshtein) {
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3u);
  EXPECT_EQ(edit_distance("", "abc"), 3u);
  EXPECT_EQ(edit_distance("recieving_deg", "receding_deg"), 2u);
  EXPECT_EQ(edit_distance("same", "same"), 0u);
}

TEST(NearestName, OnlyWhenReasonablyClose) {
  const std::vector<std::string> names{"sim", "comp", "demo", "info"};
  EXPECT_EQ(nearest_name("sin", names), "sim");
  EXPECT_EQ(nearest_name("compp", names), "comp");
  EXPECT_EQ(nearest_name("render", names), "");
  EXPECT_EQ(nearest_name("x", {}), "");
}

}  // namespace
}  // namespace rivulet::core
