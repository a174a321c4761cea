// Whole-command tests of `rivulet sim` with texture maps named in config files: a map path is
// relative to the file that set the key (a preset's map to the preset), and a map is an input
// that no output may overwrite.
#include <filesystem>
#include <fstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "shell_run.h"

namespace rivulet::test {
namespace {

using ::testing::HasSubstr;
namespace fs = std::filesystem;

// presets/glass.yaml names maps/aff.png (beside the preset); shots/a/shot.yaml extends it.
void write_shot(const TempDir& dir) {
  fs::create_directories(dir.path() / "presets/maps");
  fs::create_directories(dir.path() / "shots/a");
  std::ofstream(dir.path() / "presets/glass.yaml")
      << "surface: { affinity_map: maps/aff.png, grid: [4, 4] }\n";
  std::ofstream(dir.path() / "shots/a/shot.yaml")
      << "extends: ../../presets/glass.yaml\nseed: 1\npane: { width_m: 0.1, height_m: 0.1 }\n"
      << "rain: { rate_mm_h: 0 }\n";
}

TEST(SimMaps, APresetsMapIsFoundBesideThePreset) {
  const TempDir dir("sim-maps-preset");
  write_shot(dir);
  const ShellResult r = run_shell(
      "oiiotool --pattern constant:color=0.5 8x8 1 -d uint8 -o presets/maps/aff.png\n"
      "rivulet sim --config shots/a/shot.yaml --frames 1 -q --json s.json\n"
      "rm presets/maps/aff.png\n"
      "rivulet sim --config shots/a/shot.yaml --frames 1 -q || echo status $?",
      dir.path());
  EXPECT_EQ(r.status, 0) << r.output;
  // Without the map the error names it where the preset says it is, not beside the shot.
  const std::string map = (dir.path() / "presets/maps/aff.png").string();
  EXPECT_THAT(r.output, HasSubstr("surface.affinity_map: map '" + map + "'"));
  EXPECT_THAT(r.output, HasSubstr("status 1"));
  EXPECT_TRUE(fs::is_regular_file(dir.path() / "s.json"));
}

TEST(SimMaps, AnOutputMayNotOverwriteAMap) {
  const TempDir dir("sim-maps-input");
  write_shot(dir);
  const ShellResult r = run_shell(
      "oiiotool --pattern constant:color=0.5 8x8 1 -d uint8 -o presets/maps/aff.png\n"
      "rivulet sim --config shots/a/shot.yaml --frames 1 --points presets/maps/aff.png",
      dir.path());
  EXPECT_EQ(r.status, 1);
  const std::string map = (dir.path() / "presets/maps/aff.png").string();
  EXPECT_THAT(r.output, HasSubstr("--points 'presets/maps/aff.png' would overwrite the input '" +
                                  map + "' (surface.affinity_map)"));
}

TEST(SimMaps, AnAffinityMapAboveOneIsAnError) {
  const TempDir dir("sim-maps-range");
  write_shot(dir);
  const ShellResult r = run_shell(
      "oiiotool --pattern constant:color=50 8x8 1 -d float -o presets/maps/aff.exr\n"
      "sed -i 's/aff.png/aff.exr/' presets/glass.yaml\n"
      "rivulet sim --config shots/a/shot.yaml --frames 1 -q",
      dir.path());
  EXPECT_EQ(r.status, 1) << r.output;
  const std::string map = (dir.path() / "presets/maps/aff.exr").string();
  EXPECT_THAT(r.output, HasSubstr("surface.affinity_map: map '" + map +
                                  "' has values up to 50 in its first channel; an affinity map "
                                  "holds 0 to 1 (its 8-bit code value over 255)"));
}

}  // namespace
}  // namespace rivulet::test
