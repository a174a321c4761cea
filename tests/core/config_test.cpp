// Tests of config loading: YAML syntax errors with locations, duplicate keys, --set overrides,
// extends presets (deep merge, lists, cycles, missing presets), locations across files, paths
// relative to their file, preset folders, and the did-you-mean helpers.
#include "rivulet/core/config.h"

#include <cstdlib>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "config_test_util.h"

namespace rivulet::core {
namespace {

using namespace rivulet::core::test;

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
  EXPECT_EQ(what_of([&] { config.apply_set("drops[99999999999999999999].volume_ul=1"); }),
            "--set 'drops[99999999999999999999].volume_ul=1': list index 99999999999999999999 in "
            "'drops[99999999999999999999].volume_ul' is too large");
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

TEST(ConfigLocations, DottedKeysWithListIndices) {
  Config c = Config::load_string(
      "pane:\n  tilt_deg: 80\ndrops:\n  - {volume_ul: 1}\n  - volume_ul: 2\n", "c.yaml", {});
  EXPECT_EQ(c.location("pane.tilt_deg").str(), "c.yaml:2:13");
  EXPECT_EQ(c.key_location("pane.tilt_deg").str(), "c.yaml:2:3");
  EXPECT_EQ(c.location("drops[1].volume_ul").str(), "c.yaml:5:16");
  EXPECT_EQ(c.key_location("drops[1].volume_ul").str(), "c.yaml:5:5");
  EXPECT_EQ(c.location("drops[0]").str(), "c.yaml:4:5");
  EXPECT_EQ(c.location("drops[2]").str(), "");
  EXPECT_EQ(c.location("pane.nope").str(), "");
  EXPECT_EQ(c.location("pane[0]").str(), "");
  c.apply_set("drops[0].volume_ul=3");
  EXPECT_EQ(c.location("drops[0].volume_ul").str(), "--set");
  EXPECT_EQ(c.location("drops[1].volume_ul").str(), "c.yaml:5:16");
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
  EXPECT_EQ(what_of([] { Config::load_file("/nonexistent/rivulet/x.yaml", {}); }),
            "cannot read config file '/nonexistent/rivulet/x.yaml'");
  TempDir dir;
  EXPECT_EQ(what_of([&] { Config::load_file(dir.str(), {}); }),
            "cannot read config file '" + dir.str() + "': it is a folder");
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

TEST(ConfigExtends, AChainDeeperThanTheBoundIsAnErrorNotACrash) {
  TempDir dir;
  for (int i = 0; i < 40; ++i) {
    dir.write(fmt::format("c{}.yaml", i), fmt::format("extends: c{}.yaml\n", i + 1));
  }
  dir.write("c40.yaml", "seed: 3\n");
  EXPECT_EQ(what_of([&] { Config::load_file(dir.str() + "/c0.yaml", {}); }),
            dir.str() + "/c31.yaml:1:10: extends: '" + dir.str() +
                "/c32.yaml' is more than 32 files deep (from c0.yaml)");
  // 32 files deep is allowed.
  dir.write("c31.yaml", "seed: 4\n");
  EXPECT_EQ(Config::load_file(dir.str() + "/c0.yaml", {}).root().find("seed")->text(), "4");
}

TEST(ConfigExtends, AFileNamedManyTimesIsLoadedOnce) {
  // 30 levels of `extends: [a, a]` name the last file 2^30 times; loaded once each, it is instant.
  TempDir dir;
  for (int i = 0; i < 30; ++i) {
    dir.write(fmt::format("l{}.yaml", i), fmt::format("extends: [l{0}.yaml, l{0}.yaml]\n", i + 1));
  }
  dir.write("l30.yaml", "pane: {tilt_deg: 12}\n");
  const Config config = Config::load_file(dir.str() + "/l0.yaml", {});
  EXPECT_DOUBLE_EQ(test_schema().resolve(config).number("pane.tilt_deg"), 12.0);
  EXPECT_EQ(config.location("pane.tilt_deg").str(), dir.str() + "/l30.yaml:1:18");
}

TEST(ConfigExtends, NonRegularFilesAreRefusedBeforeTheyAreRead) {
  EXPECT_EQ(what_of([] { Config::load_string("extends: /dev/zero\n", "c.yaml", {}); }),
            "c.yaml:1:10: cannot read config file '/dev/zero': it is not a regular file");
  EXPECT_EQ(what_of([] { Config::load_file("/dev/zero", {}); }),
            "cannot read config file '/dev/zero': it is not a regular file");
}

TEST(ConfigExtends, AnExtendedFileThatIsNoConfigIsNamedNotPrinted) {
  TempDir dir;
  const std::string passwd = dir.write(
      "passwd",
      "root:x:0:0:root:/root:/bin/bash\ndaemon:x:1:1:daemon:/usr/sbin:/usr/sbin/nologin\n");
  const std::string text =
      what_of([&] { Config::load_string("extends: " + passwd + "\n", "c.yaml", {}); });
  EXPECT_EQ(text.find("daemon"), std::string::npos) << text;
  EXPECT_EQ(text.find("/bin/bash"), std::string::npos) << text;
  EXPECT_NE(text.find(passwd), std::string::npos) << text;
}

TEST(ConfigYaml, NestingIsBoundedWithALocation) {
  const std::string deep = std::string(100000, '[') + std::string(100000, ']');
  EXPECT_EQ(what_of([&] { Config::load_string("drops: " + deep + "\n", "c.yaml", {}); }),
            "c.yaml:1:71: lists and maps nested more than 64 deep");
}

TEST(ConfigYaml, ALongBadValueIsCutInTheMessage) {
  const std::string value(100000, '7');
  const std::string text = error_of("pane: {drops_side: " + value + "}\n");
  EXPECT_LT(text.size(), 400u) << text.substr(0, 400);
  EXPECT_NE(text.find("(100000 bytes)"), std::string::npos) << text.substr(0, 400);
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
