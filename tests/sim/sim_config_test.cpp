// The simulation's config: defaults and units, and bad values rejected with messages naming
// key, value and allowed range.
#include "rivulet/sim/sim_config.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "error_text.h"
#include "rivulet/core/error.h"

namespace rivulet::sim {
namespace {

SimParams params_of(const std::string& yaml) {
  const core::Config c = core::Config::load_string(yaml, "c.yaml");
  return params_from_config(sim_schema().resolve(c), &c);
}

std::string error_of(const std::string& yaml) {
  return test::error_text<ConfigError>([&] { params_of(yaml); });
}

TEST(SimConfig, IssueExampleInSIUnits) {
  const SimParams p = params_of(
      "seed: 7\n"
      "time: { fps: 24, substeps: 8, start_frame: 1001, preroll_s: 2 }\n"
      "pane: { width_m: 0.5, height_m: 0.4, tilt_deg: 90, drops_side: near, "
      "glass_thickness_mm: 5 }\n"
      "surface: { advancing_deg: 45, receding_deg: 15, aff: 5.0, roughness: 0.0, cell_mm: 4 }\n"
      "rain: { rate_mm_h: [[1, 0], [48, 20]] }\n"
      "wind: { vector_m_s: [0.5, 0] }\n"
      "environment: { humidity: 0.5, temperature_c: 20 }\n"
      "drops: [ { x_m: 0.25, y_m: 0.40, volume_ul: 5 } ]\n");
  EXPECT_EQ(p.seed, 7u);
  EXPECT_EQ(p.time.start_frame, 1001);
  EXPECT_EQ(p.time.preroll_s, 2);
  EXPECT_EQ(p.pane.drops_side, DropsSide::Near);
  EXPECT_DOUBLE_EQ(p.pane.glass_thickness_m, 0.005);
  EXPECT_DOUBLE_EQ(p.surface.cell_m, 0.004);
  EXPECT_NEAR(p.rain.rate_mm_h.at(24.5), 10.0, 1e-12);
  EXPECT_EQ(p.wind.vector_m_s.at(3)[0], 0.5);
  ASSERT_EQ(p.drops.size(), 1u);
  EXPECT_NEAR(p.drops[0].volume_m3, 5e-9, 1e-22);
}

TEST(SimConfig, WeatherKeysInTheCameraFrame) {
  const SimParams p = params_of(
      "pane: { tilt_deg: 30, drops_side: near, velocity_m_s: [0, -17.3, 10] }\n"
      "wind: { air_m_s: [1, 0, 2.5], boundary_factor: 0.4 }\n"
      "rain: { splash: false, condensation_nucleation: 0.05 }\n");
  EXPECT_EQ(p.pane.velocity_m_s, (std::array<double, 3>{0, -17.3, 10}));
  EXPECT_EQ(p.wind.air_m_s, (std::array<double, 3>{1, 0, 2.5}));
  EXPECT_EQ(p.wind.boundary_factor, 0.4);
  EXPECT_FALSE(p.rain.splash);
  EXPECT_EQ(p.rain.condensation_nucleation, 0.05);
  const SimParams d = params_of("seed: 1\n");
  EXPECT_EQ(d.wind.air_m_s, (std::array<double, 3>{0, 0, 0}));
  EXPECT_TRUE(d.rain.splash);
  EXPECT_EQ(d.surface.max_radius_m, 0.0);  // no art-direction cap unless asked for
  EXPECT_THAT(error_of("wind: { air_m_s: [1, 2] }\n"),
              testing::HasSubstr("wind.air_m_s: expected [x, y, z], got"));
  EXPECT_THAT(error_of("pane:\n  velocity_m_s: [0, 0, 900]\n"), testing::HasSubstr(":2:"));
  EXPECT_THAT(error_of("pane:\n  velocity_m_s: [0, 0, 900]\n"),
              testing::HasSubstr("pane.velocity_m_s[2] = 900 is out of range [-200, 200]"));
}

TEST(SimConfig, GridOverridesCellSize) {
  const SimParams p = params_of("surface: { grid: [10, 12] }\n");
  EXPECT_EQ(p.surface.grid_cols, 10);
  EXPECT_EQ(p.surface.grid_rows, 12);
  EXPECT_THAT(error_of("surface: { grid: [10.5, 12] }\n"), testing::HasSubstr("surface.grid"));
}

TEST(SimConfig, NegativeVolumeRejected) {
  const std::string e = error_of("drops: [ { x_m: 0.1, y_m: 0.1, volume_ul: -2 } ]\n");
  EXPECT_THAT(e, testing::HasSubstr("volume_ul"));
  EXPECT_THAT(e, testing::HasSubstr("-2"));
  EXPECT_THAT(e, testing::HasSubstr("range"));
}

TEST(SimConfig, RecedingAboveAdvancingRejectedWithLine) {
  const std::string e = error_of("surface:\n  advancing_deg: 40\n  receding_deg: 60\n");
  EXPECT_THAT(e, testing::HasSubstr("c.yaml:3"));
  EXPECT_THAT(e, testing::HasSubstr("surface.receding_deg = 60"));
  EXPECT_THAT(e, testing::HasSubstr("advancing_deg = 40"));
}

TEST(SimConfig, TiltAndFpsRanges) {
  const std::string tilt = error_of("pane: { tilt_deg: 200 }\n");
  EXPECT_THAT(tilt, testing::HasSubstr("pane.tilt_deg = 200"));
  EXPECT_THAT(tilt, testing::HasSubstr("[0, 180]"));
  const std::string fps = error_of("time: { fps: 0 }\n");
  EXPECT_THAT(fps, testing::HasSubstr("time.fps = 0"));
  EXPECT_THAT(fps, testing::HasSubstr("range"));
}

TEST(SimConfig, UnknownKeyRejectedWithSuggestion) {
  const std::string e = error_of("surface: { recieding_deg: 10 }\n");
  EXPECT_THAT(e, testing::HasSubstr("surface.recieding_deg"));
  EXPECT_THAT(e, testing::HasSubstr("surface.receding_deg"));
}

TEST(SimConfig, ScriptedDropNeedsPositionAndVolume) {
  EXPECT_THAT(error_of("drops: [ { x_m: 0.1, volume_ul: 2 } ]\n"),
              testing::HasSubstr("drops[0].y_m is required"));
}

TEST(SimConfig, AScriptedDropOffThePaneIsAnError) {
  EXPECT_EQ(error_of("pane: { width_m: 0.5, height_m: 0.4 }\n"
                     "drops:\n  - { x_m: 0.1, y_m: 0.1, volume_ul: 2 }\n"
                     "  - { x_m: 5, y_m: 0.1, volume_ul: 2 }\n"),
            "c.yaml:4:12: drops[1].x_m = 5 is off the pane (0 to 0.5 m, pane.width_m)");
  EXPECT_EQ(error_of("pane: { width_m: 0.5, height_m: 0.4 }\n"
                     "drops: [ { x_m: 0.1, y_m: -0.01, volume_ul: 2 } ]\n"),
            "c.yaml:2:27: drops[0].y_m = -0.01 is off the pane (0 to 0.4 m, pane.height_m)");
  EXPECT_EQ(params_of("pane: { width_m: 0.5, height_m: 0.4 }\n"
                      "drops: [ { x_m: 0.5, y_m: 0, volume_ul: 2 } ]\n")
                .drops.size(),
            1u);  // the edges are on the pane
}

TEST(SimConfig, EveryPresetResolves) {
  const std::string dir = std::string(RIVULET_SOURCE_DIR) + "/config/presets/";
  for (const char* name : {"clean-glass", "aged-window", "dirty-glass", "coated-glass",
                           "windshield", "condensation", "rainforest"}) {
    const core::Config c = core::Config::load_file(dir + name + ".yaml");
    const SimParams p = params_from_config(sim_schema().resolve(c), &c);
    EXPECT_LE(p.surface.receding_deg, p.surface.advancing_deg) << name;
  }
  const core::Config coated = core::Config::load_file(dir + "coated-glass.yaml");
  EXPECT_EQ(params_from_config(sim_schema().resolve(coated)).surface.advancing_deg, 105);
  const core::Config forest = core::Config::load_file(dir + "rainforest.yaml");
  EXPECT_EQ(params_from_config(sim_schema().resolve(forest)).surface.gradient,
            AffinityGradient::Diagonal);
}

TEST(SimConfig, ExtendsAPresetByName) {
  const SimParams p = params_of("extends: aged-window\nsurface: { receding_deg: 10 }\n");
  EXPECT_EQ(p.surface.advancing_deg, 45);
  EXPECT_EQ(p.surface.receding_deg, 10);
}

}  // namespace
}  // namespace rivulet::sim
