// `rivulet comp` with every --layers option, read back by tools no one here wrote: exrheader
// for each layer's channels and pixel types, oiiotool --ch/--printstats for their values
// against independent figures (the identity STMap away from the water, the drop's velocity from
// `rivulet sim --points` as its motion in plate pixels, coverages in 0..1), and no NaN/Inf in
// any of them when the plate's colour conversion makes some (docs/comp.md "Output", docs/color.md).
#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "shell_run.h"
#include "tool_output.h"

namespace rivulet::test {
namespace {

using ::testing::HasSubstr;

// One 60 uL drop sliding down a vertical 0.1 m pane, two frames, and a 128 x 128 gradient plate
// the pane fills (1280 plate pixels a metre); frame 2 comped with every layer.
const char* const kScene =
    "cat > c.yaml <<'EOF'\n"
    "seed: 3\ntime: { fps: 24, substeps: 8 }\n"
    "pane: { width_m: 0.1, height_m: 0.1, tilt_deg: 90 }\n"
    "rain: { rate_mm_h: 0 }\nenvironment: { humidity: 1.0 }\n"
    "drops:\n  - { x_m: 0.05, y_m: 0.08, volume_ul: 60 }\n"
    "EOF\n"
    "rivulet sim --config c.yaml --frames 1-2 --aov a.####.exr --points p.####.csv "
    "--resolution 128x128 -q\n"
    "oiiotool --pattern fill:topleft=0.1,0.2,0.8:topright=0.9,0.2,0.1:bottomleft=0.2,0.9,0.3:"
    "bottomright=0.8,0.8,0.8 128x128 3 -d half -o plate.0002.exr\n"
    "rivulet comp --plate plate.####.exr --plate-colorspace ACEScg --aov a.####.exr "
    "--out o.####.exr --frames 2 --trails 2 --layers drops,trails,stmap,motion,cryptomatte -q\n";

constexpr double kPixelsPerMetre = 128 / 0.1;
constexpr double kFps = 24;

// Velocity (m/s) of the drop with `id` in a `rivulet sim --points` CSV
// (id,x_m,y_m,vx_m_s,vy_m_s,volume_ul,moving).
std::pair<double, double> velocity_of(const std::string& csv, int id) {
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    int i = 0;
    double x = 0, y = 0, vx = 0, vy = 0;
    if (std::sscanf(line.c_str(), "%d,%lf,%lf,%lf,%lf", &i, &x, &y, &vx, &vy) == 5 && i == id) {
      return {vx, vy};
    }
  }
  return {std::nan(""), std::nan("")};
}

// A whole number as the comp's warnings print it.
std::string fmt_count(double count) {
  return std::to_string(static_cast<long>(std::llround(count)));
}

TEST(CompLayers, ExrheaderAndOiiotoolReadEveryLayer) {
  const TempDir dir("comp-layers");
  const ShellResult r = run_shell(
      std::string(kScene) +
          "exrheader o.0002.exr\n"
          "echo '== all'; oiiotool o.0002.exr --ch drops.A,trails.A,stmap.R,stmap.G,stmap.B,"
          "forward.A,backward.A,CryptoDrops00.G,CryptoDrops00.A --printstats\n"
          "echo '== premultiplied'; oiiotool o.0002.exr --ch drops.A,drops.A,drops.A "
          "o.0002.exr --ch drops.R,drops.G,drops.B --sub --printstats\n"
          "echo '== corner'; oiiotool o.0002.exr --ch stmap.R,stmap.G,drops.A,trails.A "
          "--cut 32x28+0+100 --printstats\n"
          "echo '== motion'; oiiotool o.0002.exr --ch forward.u,forward.v,backward.u,backward.v "
          "--printstats\n",
      dir.path());
  ASSERT_EQ(r.status, 0) << r.output;
  // Channels and pixel types: the beauty and colour layers half, data layers float.
  expect_exr_channels(r.output,
                      {"R", "G", "B", "drops.R", "drops.G", "drops.B", "drops.A", "trails.R",
                       "trails.G", "trails.B", "trails.A"},
                      "16-bit floating-point");
  expect_exr_channels(r.output,
                      {"stmap.R", "stmap.G", "stmap.B", "forward.u", "forward.v", "forward.A",
                       "backward.u", "backward.v", "backward.A", "CryptoDrops00.R",
                       "CryptoDrops00.G", "CryptoDrops00.B", "CryptoDrops00.A", "CryptoDrops01.R",
                       "CryptoDrops01.G", "CryptoDrops01.B", "CryptoDrops01.A"},
                      "32-bit floating-point");
  EXPECT_THAT(r.output, HasSubstr("cryptomatte/b77259b/name (type string): \"CryptoDrops\""));
  EXPECT_THAT(r.output, HasSubstr("\"drop 1\":"));

  // Coverages in 0..1, a fully covered drop centre; the STMap points into the image here (no
  // total internal reflection on this pane), its third channel 0; one coverage for all layers.
  const auto min = oiiotool_stats(r.output, "== all", "Min"),
             max = oiiotool_stats(r.output, "== all", "Max"),
             avg = oiiotool_stats(r.output, "== all", "Avg");
  ASSERT_EQ(min.size(), 9u) << r.output;
  ASSERT_EQ(max.size(), 9u) << r.output;
  for (std::size_t c : {0u, 1u, 5u, 6u, 7u}) {
    EXPECT_GE(min[c], 0.0) << c;
    EXPECT_LE(max[c], 1.0) << c;
  }
  EXPECT_EQ(max[0], 1.0);  // drops.A at the drop's centre
  EXPECT_GT(max[1], 0.0);  // trails behind it
  for (std::size_t c : {2u, 3u}) {
    EXPECT_GT(min[c], 0.0) << c;
    EXPECT_LT(max[c], 1.0) << c;
  }
  EXPECT_EQ(min[4], 0.0);
  EXPECT_EQ(max[4], 0.0);
  EXPECT_NEAR(avg[5], avg[7], 1e-6);  // forward.A = the first Cryptomatte rank's coverage
  EXPECT_NEAR(avg[6], avg[7], 1e-6);  // = backward.A (one drop: one rank)
  EXPECT_NEAR(avg[0], avg[7], 1e-3);  // = drops.A, to half precision
  // Premultiplied: drops' A - RGB >= 0 everywhere (the plate is in 0..1).
  const auto premultiplied = oiiotool_stats(r.output, "== premultiplied", "Min");
  ASSERT_EQ(premultiplied.size(), 3u) << r.output;
  for (double v : premultiplied) EXPECT_GE(v, -1e-3);

  // Away from the water (bottom-left 32 x 28 pixels, rows 100-127), the identity map: s = (x +
  // 0.5) / 128 over x = 0..31, t = 1 - (y + 0.5) / 128 over y = 100..127; no drop, no trail.
  const auto cmin = oiiotool_stats(r.output, "== corner", "Min"),
             cmax = oiiotool_stats(r.output, "== corner", "Max"),
             cavg = oiiotool_stats(r.output, "== corner", "Avg");
  ASSERT_EQ(cavg.size(), 4u) << r.output;
  EXPECT_NEAR(cavg[0], 16.0 / 128, 1e-6);
  EXPECT_NEAR(cavg[1], 1 - 114.0 / 128, 1e-6);
  EXPECT_NEAR(cmin[0], 0.5 / 128, 1e-6);
  EXPECT_NEAR(cmax[0], 31.5 / 128, 1e-6);
  EXPECT_NEAR(cmin[1], 1 - 127.5 / 128, 1e-6);
  EXPECT_NEAR(cmax[1], 1 - 100.5 / 128, 1e-6);
  EXPECT_EQ(cmax[2], 0.0);
  EXPECT_EQ(cmax[3], 0.0);

  // Motion: the sliding drop (id 1) moves its velocity over one frame, in plate pixels (u
  // right, v up); forward and backward opposite. The other drop, a bead it left, is at rest.
  const auto [vx, vy] = velocity_of(read_text(dir.path() / "p.0002.csv"), 1);
  const double u_px = vx / kFps * kPixelsPerMetre, v_px = vy / kFps * kPixelsPerMetre;
  ASSERT_GT(u_px, 1.0) << r.output;
  ASSERT_LT(v_px, -5.0) << r.output;
  const auto mmin = oiiotool_stats(r.output, "== motion", "Min"),
             mmax = oiiotool_stats(r.output, "== motion", "Max");
  ASSERT_EQ(mmin.size(), 4u) << r.output;
  const double tolerance = 0.005 * std::hypot(u_px, v_px);  // the AOVs' half floats
  EXPECT_NEAR(mmax[0], u_px, tolerance);
  EXPECT_NEAR(mmin[1], v_px, tolerance);
  EXPECT_NEAR(mmin[2], -u_px, tolerance);
  EXPECT_NEAR(mmax[3], -v_px, tolerance);
  EXPECT_EQ(mmin[0], 0.0);
  EXPECT_EQ(mmax[1], 0.0);
}

// An ACEScg plate labelled "ARRI LogC3 (EI800)": its 10.0 squares decode past float's range, and
// the matrix to ACEScg makes NaN of the infinities. The comp says so on stderr, with the count
// oiiotool finds doing the same conversion on the same config and the two spaces, puts the
// warning in --json, exits 0, and writes no NaN/Inf into any channel of any layer.
TEST(CompLayers, NanAndInfFromTheConversionAreCountedAndKeptOut) {
  const TempDir dir("comp-nonfinite");
  const std::string config = std::string(RIVULET_SOURCE_DIR) + "/config/ocio/config.ocio";
  const std::string logc = "'ARRI LogC3 (EI800)'";
  const ShellResult r =
      run_shell(std::string(kScene) +
                    "oiiotool --pattern checker:width=32:height=32:color1=10,10,10,1:"
                    "color2=0.18,0.18,0.18,1 128x128 4 -d half -o logc.0002.exr\n"
                    "echo '== oiiotool'; oiiotool --colorconfig '" +
                    config + "' logc.0002.exr --colorconvert " + logc +
                    " ACEScg --printstats\n"
                    "echo '== comp'; rivulet comp --plate logc.####.exr --plate-colorspace " +
                    logc +
                    " --aov a.####.exr --out n.####.exr --frames 2 "
                    "--layers drops,trails,stmap,motion,cryptomatte --json n.json 2> err.txt\n"
                    "cat err.txt; echo '== out'; oiiotool n.0002.exr --printstats\n",
                dir.path());
  ASSERT_EQ(r.status, 0) << r.output;
  const auto nan = oiiotool_stats(r.output, "== oiiotool", "NanCount");
  const auto inf = oiiotool_stats(r.output, "== oiiotool", "InfCount");
  ASSERT_EQ(nan.size(), 4u) << r.output;
  ASSERT_EQ(inf.size(), 4u) << r.output;
  double count = 0;
  for (std::size_t c = 0; c < 4; ++c) count += nan[c] + inf[c];
  ASSERT_GT(count, 0) << r.output;
  const std::string warning = fmt_count(count);
  const std::string err = read_text(dir.path() / "err.txt");
  EXPECT_THAT(err, HasSubstr("rivulet WARNING: frame 2: converting plate 'logc.0002.exr' from "
                             "'ARRI LogC3 (EI800)' to 'ACEScg' gave " +
                             warning + " NaN/Inf values"));
  EXPECT_THAT(read_text(dir.path() / "n.json"), HasSubstr("gave " + warning + " NaN/Inf values"));
  const auto out_nan = oiiotool_stats(r.output, "== out", "NanCount");
  const auto out_inf = oiiotool_stats(r.output, "== out", "InfCount");
  ASSERT_GE(out_nan.size(), 29u) << r.output;  // R G B A and 25 layer channels
  ASSERT_EQ(out_inf.size(), out_nan.size()) << r.output;
  for (std::size_t c = 0; c < out_nan.size(); ++c) {
    EXPECT_EQ(out_nan[c], 0) << c;
    EXPECT_EQ(out_inf[c], 0) << c;
  }
}

}  // namespace
}  // namespace rivulet::test
