// Whole-command tests of `rivulet sim`'s per-frame outputs (DESIGN.md "Per-frame outputs"), read
// back by tools no one here wrote: OpenImageIO's Python module (/usr/bin/python3), exrheader and
// oiiotool.
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "shell_run.h"

namespace rivulet::test {
namespace {

using ::testing::HasSubstr;
namespace fs = std::filesystem;

constexpr double kPi = 3.14159265358979323846;

// A still pane (flat, no rain, no wind, saturated air) with the given drops (x_m, y_m, uL).
void write_config(const fs::path& path, const std::string& side, double width_m, double height_m,
                  const std::vector<std::array<double, 3>>& drops) {
  std::ofstream out(path);
  out << "seed: 1\ntime: { fps: 24, substeps: 8 }\n"
      << "pane: { width_m: " << width_m << ", height_m: " << height_m
      << ", tilt_deg: 0, drops_side: " << side << " }\n"
      << "surface: { advancing_deg: 61, receding_deg: 59, aff: 5.0, roughness: 0.0, grid: [10, "
         "10] }\n"
      << "rain: { rate_mm_h: 0 }\nwind: { vector_m_s: [0, 0] }\nenvironment: { humidity: 1.0 }\n"
      << "drops:\n";
  for (const auto& d : drops)
    out << "  - { x_m: " << d[0] << ", y_m: " << d[1] << ", volume_ul: " << d[2] << " }\n";
}

// Values printed by a Python snippet, one per line.
std::vector<double> numbers(const std::string& text) {
  std::vector<double> v;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    try {
      v.push_back(std::stod(line));
    } catch (...) {
    }
  }
  return v;
}

class SimAovSide : public ::testing::TestWithParam<std::string> {};

TEST_P(SimAovSide, SingleDropIsWhereTheConventionsPutIt) {
  const TempDir dir("sim-aov");
  const std::string side = GetParam();
  write_config(dir.path() / "c.yaml", side, 0.1, 0.1, {{0.03, 0.07, 10.0}});
  const ShellResult r = run_shell(
      "rivulet sim --config c.yaml --frames 1-2 --aov a.####.exr --resolution 512x512 -q\n"
      "exrheader a.0002.exr\n"
      "/usr/bin/python3 - <<'EOF'\n"
      "import OpenImageIO as o\n"
      "b = o.ImageBuf('a.0002.exr'); n = list(b.spec().channelnames); p = b.get_pixels(o.FLOAT)\n"
      "c = lambda name: p[:, :, n.index(name)]\n"
      "row, col = int((0.1 - 0.07) / 0.1 * 512), int(0.03 / 0.1 * 512)\n"
      "print(c('mask.Y')[row, col]); print(c('mask.Y')[511 - row, 511 - col])\n"
      "print(c('thickness.Y').sum() * (0.1 / 512) ** 2 * 1e9)\n"
      "print(c('N.Z')[row, col]); print(c('N.X')[row, col + 5]); print(c('N.Y')[row - 5, col])\n"
      "print(c('mass.Y')[row, col]); print(c('N.Z')[0, 0])\n"
      "print(((c('N.X') ** 2 + c('N.Y') ** 2 + c('N.Z') ** 2 - 1) ** 2).max() ** 0.5)\n"
      "EOF\n",
      dir.path());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("rivulet/dropsSide (type string): \"" + side + "\""));
  EXPECT_THAT(r.output, HasSubstr("rivulet/paneSize (type v2f): (0.1 0.1)"));
  EXPECT_THAT(r.output, HasSubstr("rivulet/glassThickness (type float): 0.005"));  // 5 mm default
  EXPECT_THAT(r.output, HasSubstr("rivulet/frame (type int): 2"));
  EXPECT_THAT(r.output, HasSubstr("framesPerSecond (type rational): 24/1"));
  EXPECT_THAT(r.output, HasSubstr("sim --config c.yaml --frames 1-2 --aov a.####.exr"));
  EXPECT_THAT(r.output,
              ::testing::ContainsRegex("rivulet/configHash \\(type string\\): \"[0-9a-f]{16}\""));
  EXPECT_THAT(r.output, HasSubstr("thickness.Y, 32-bit floating-point"));
  EXPECT_THAT(r.output, HasSubstr("N.X, 16-bit floating-point"));
  const std::vector<double> v = numbers(r.output);
  ASSERT_EQ(v.size(), 9u) << r.output;
  const double sign = side == "near" ? 1 : -1;
  EXPECT_GT(v[0], 0.99);                   // mask at the drop (upper left)
  EXPECT_EQ(v[1], 0.0);                    // nothing at the mirrored position
  EXPECT_NEAR(v[2], 10.0, 0.2);            // 10 uL within 2 %
  EXPECT_NEAR(v[3], sign, 0.01);           // apex normal: +z near, -z far
  EXPECT_GT(v[4], 0.05);                   // right of the centre the normal leans right
  EXPECT_GT(v[5], 0.05);                   // above the centre (rows up) it leans up
  EXPECT_NEAR(v[6], 998.2 * 10e-9, 1e-9);  // Dmass: the drop's mass in kg
  EXPECT_NEAR(v[7], sign, 1e-3);           // dry glass: the flat normal of that side
  EXPECT_LT(v[8], 2e-3);                   // unit normals (half precision)
}

INSTANTIATE_TEST_SUITE_P(BothSides, SimAovSide, ::testing::Values("near", "far"));

TEST(SimAov, TwoDropsWithRimsAFifthOfARadiusApartAreOneShape) {
  const TempDir dir("sim-aov-pair");
  // 5 uL at 60 degrees: a = cbrt(6V / (pi t (3 + t^2))), t = tan 30 degrees.
  const double t = std::tan(kPi / 6);
  const double a = std::cbrt(6 * 5e-9 / (kPi * t * (3 + t * t)));
  const double x1 = 0.02, x2 = x1 + 2.2 * a, y = 0.05 - 0.5 * 0.1 / 1000;  // a row centre
  write_config(dir.path() / "c.yaml", "far", 0.1, 0.1, {{x1, y, 5.0}, {x2, y, 5.0}});
  std::ostringstream script;
  script << "rivulet sim --config c.yaml --frames 1 --aov a.exr --resolution 1000x1000 -q\n"
         << "/usr/bin/python3 - <<'EOF'\n"
         << "import OpenImageIO as o\n"
         << "b = o.ImageBuf('a.exr'); n = list(b.spec().channelnames); p = b.get_pixels(o.FLOAT)\n"
         << "row = 500; c1, c2 = int(" << x1 << " / 1e-4), int(" << x2 << " / 1e-4)\n"
         << "print(p[row, c1:c2 + 1, n.index('mask.Y')].min())\n"
         << "print(p[row, c1:c2 + 1, n.index('thickness.Y')].min())\n"
         << "EOF\n";
  const ShellResult r = run_shell(script.str(), dir.path());
  ASSERT_EQ(r.status, 0) << r.output;
  const std::vector<double> v = numbers(r.output);
  ASSERT_EQ(v.size(), 2u) << r.output;
  EXPECT_GT(v[0], 0.5);  // the mask never drops below one half between the centres
  EXPECT_GT(v[1], 0.0);  // and there is water all the way
}

TEST(SimAov, UnwritableFolderIsReportedBeforeTheSimulationStarts) {
  const TempDir dir("sim-aov-unwritable");
  write_config(dir.path() / "c.yaml", "far", 0.1, 0.1, {{0.05, 0.05, 1.0}});
  std::ofstream(dir.path() / "blocked") << "a file where a folder should be";
  const ShellResult r = run_shell(
      "rivulet sim --config c.yaml --frames 1-100000 --points p.####.csv "
      "--aov blocked/a.####.exr -q",
      dir.path());
  EXPECT_EQ(r.status, 1);
  EXPECT_THAT(r.output, HasSubstr("rivulet ERROR: --aov: cannot write 'blocked/a.0001.exr'"));
  EXPECT_THAT(r.output, HasSubstr("cannot create folder 'blocked'"));
  EXPECT_FALSE(fs::exists(dir.path() / "p.0001.csv"));  // no frame was simulated
}

TEST(SimAov, MissingOutputFoldersAreMade) {
  const TempDir dir("sim-aov-mkdir");
  write_config(dir.path() / "c.yaml", "far", 0.1, 0.1, {{0.05, 0.05, 1.0}});
  const ShellResult r = run_shell(
      "rivulet sim --config c.yaml --frames 1-2 --aov shot/aov/a.####.exr "
      "--resolution 32x32 -q",
      dir.path());
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(fs::is_regular_file(dir.path() / "shot/aov/a.0001.exr"));
  EXPECT_TRUE(fs::is_regular_file(dir.path() / "shot/aov/a.0002.exr"));
}

TEST(SimAov, NoClobberRefusesExistingFramesBeforeStarting) {
  const TempDir dir("sim-aov-noclobber");
  write_config(dir.path() / "c.yaml", "far", 0.1, 0.1, {{0.05, 0.05, 1.0}});
  std::ofstream(dir.path() / "a.0002.exr") << "keep me";
  const ShellResult r = run_shell(
      "rivulet sim --config c.yaml --frames 1-2 --aov a.####.exr --no-clobber -q", dir.path());
  EXPECT_EQ(r.status, 1);
  EXPECT_THAT(r.output, HasSubstr("--aov 'a.0002.exr' exists and --no-clobber is given"));
  EXPECT_FALSE(fs::exists(dir.path() / "a.0001.exr"));
  EXPECT_EQ(read_text(dir.path() / "a.0002.exr"), "keep me");
  // Without --no-clobber the frame is overwritten (farm retries rely on it).
  const ShellResult again =
      run_shell("rivulet sim --config c.yaml --frames 1-2 --aov a.####.exr -q", dir.path());
  EXPECT_EQ(again.status, 0) << again.output;
  EXPECT_NE(read_text(dir.path() / "a.0002.exr"), "keep me");
}

TEST(SimAov, BadOptionsAreRefusedByName) {
  const TempDir dir("sim-aov-options");
  write_config(dir.path() / "c.yaml", "far", 0.2, 0.1, {{0.05, 0.05, 1.0}});
  const ShellResult lossy = run_shell(
      "rivulet sim --config c.yaml --frames 1 --aov a.exr --compression dwaa", dir.path());
  EXPECT_EQ(lossy.status, 2);  // usage errors
  EXPECT_THAT(lossy.output, HasSubstr("--compression dwaa: lossy compression is refused"));
  const ShellResult res = run_shell(
      "rivulet sim --config c.yaml --frames 1 --aov a.exr --resolution 2048by1152", dir.path());
  EXPECT_EQ(res.status, 2);
  EXPECT_THAT(res.output, HasSubstr("--resolution '2048by1152': expected WIDTHxHEIGHT"));
  const ShellResult input =
      run_shell("rivulet sim --config c.yaml --frames 1 --aov c.yaml", dir.path());
  EXPECT_EQ(input.status, 1);
  EXPECT_THAT(input.output, HasSubstr("--aov 'c.yaml' would overwrite the input 'c.yaml'"));
  const ShellResult token =
      run_shell("rivulet sim --config c.yaml --frames 1-3 --aov a.exr", dir.path());
  EXPECT_EQ(token.status, 1);
  EXPECT_THAT(token.output, HasSubstr("--aov 'a.exr' has no frame token"));
}

TEST(SimAov, DefaultResolutionIs1024WideAtThePaneAspect) {
  const TempDir dir("sim-aov-default");
  write_config(dir.path() / "c.yaml", "far", 0.2, 0.1, {{0.05, 0.05, 1.0}});
  const ShellResult r = run_shell(
      "rivulet sim --config c.yaml --frames 1 --aov a.exr -q --json s.json\n"
      "oiiotool --info a.exr\ncat s.json",
      dir.path());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_THAT(r.output, ::testing::ContainsRegex("1024 x +512, 13 channel"));
  EXPECT_THAT(r.output, ::testing::ContainsRegex("\"resolution\": \\[\\s*1024,\\s*512\\s*\\]"));
}

}  // namespace
}  // namespace rivulet::test
