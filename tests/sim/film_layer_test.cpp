// Tests of the sparse fine film (film_layer.h): where a band lays its water (worked out from the
// texel centres by hand), that water is only moved, never made or lost, and what the film costs
// in memory on a 1 m^2 pane at 0.25 mm with trails as wide as drops.
#include "rivulet/sim/film_layer.h"

#include <cmath>

#include <gtest/gtest.h>

#include "rivulet/core/rng.h"

namespace rivulet::sim {
namespace {

TEST(FilmLayer, ABandCoversTheTexelCentresItSweeps) {
  FilmLayer f(0.01, 0.01, 0.001);  // 10 x 10 texels of 1 mm, centres at 0.5, 1.5, ... mm
  // a vertical band from y = 8 mm down to 2 mm, begun a texel back (9 mm), 1.2 mm either side
  // of x = 5 mm: centres x in {4.5, 5.5} (|dx| <= 1.2: 3.5 and 6.5 are 1.5 away), y in (2, 9]:
  // 2.5 ... 8.5 -> 7 rows
  const double laid = f.deposit_band(0.005, 0.008, 0.005, 0.002, 0.0012, 1e-3, 1.0);  // 1 mm
  EXPECT_NEAR(laid, 14e-9, 1e-20);
  int wet = 0;
  for (int j = 0; j < 10; ++j)
    for (int i = 0; i < 10; ++i) {
      const bool in = (i == 4 || i == 5) && j >= 2 && j <= 8;
      EXPECT_EQ(f.at(i, j) > 0, in) << i << "," << j;
      wet += f.at(i, j) > 0 ? 1 : 0;
      if (in) {
        EXPECT_NEAR(f.at(i, j), 1e-3, 1e-15);  // 1 uL a texel of 1 mm^2
      }
    }
  EXPECT_EQ(wet, 14);
  EXPECT_EQ(f.wet_texels(), 14u);
  // laid again over it: already that thick, nothing more
  EXPECT_EQ(f.deposit_band(0.005, 0.008, 0.005, 0.002, 0.0012, 1e-3, 1.0), 0.0);
}

// A drop's pass over that band, straight down and a hair off straight (a near-vertical path
// once made the split at the band's start search billions of texels): it takes the 14 texels,
// 2 of them (row 8) from the texel it began back, 12 past it, and lays its own film.
TEST(FilmLayer, ASweepTakesTheBandAndKnowsTheTexelItBeganBack) {
  for (const double dx : {0.0, 1e-12, -1e-12, 1e-9}) {
    FilmLayer f(0.01, 0.01, 0.001);
    f.deposit_band(0.005, 0.008, 0.005, 0.002, 0.0012, 1e-3, 1.0);
    const FilmLayer::Swept s = f.sweep_band(0.005, 0.008, 0.005 + dx, 0.002, 0.0012, 2e-3, 1.0);
    EXPECT_NEAR(s.taken_m3, 14e-9, 1e-20) << dx;
    EXPECT_NEAR(s.taken_back_m3, 2e-9, 1e-20) << dx;
    EXPECT_EQ(s.front_texels, 12u) << dx;
    EXPECT_NEAR(s.laid_m3, 28e-9, 1e-20) << dx;
    EXPECT_NEAR(f.volume_m3(), 28e-9, 1e-20) << dx;
  }
}

TEST(FilmLayer, ConsecutiveSegmentsOfAPathCoverEachTexelOnce) {
  FilmLayer one(0.02, 0.02, 0.0005), many(0.02, 0.02, 0.0005);
  const double x0 = 0.003, y0 = 0.017, x1 = 0.015, y1 = 0.004;
  one.deposit_band(x0, y0, x1, y1, 0.001, 1e-5, 1.0);
  double laid = 0;
  const int steps = 37;
  for (int k = 0; k < steps; ++k) {
    const double t0 = static_cast<double>(k) / steps, t1 = static_cast<double>(k + 1) / steps;
    laid += many.deposit_band(x0 + (x1 - x0) * t0, y0 + (y1 - y0) * t0, x0 + (x1 - x0) * t1,
                              y0 + (y1 - y0) * t1, 0.001, 1e-5, 1.0);
  }
  EXPECT_NEAR(laid, one.volume_m3(), 1e-6 * laid);
  for (int j = 0; j < one.rows(); ++j)
    for (int i = 0; i < one.cols(); ++i) EXPECT_EQ(one.at(i, j) > 0, many.at(i, j) > 0);
}

TEST(FilmLayer, WaterIsMovedNeverMadeOrLost) {
  FilmLayer f(0.05, 0.05, 0.0005);
  double in = 0, out = 0;
  core::Rng rng({1, 0, 0, 0, core::RngPurpose::User});
  for (int k = 0; k < 300; ++k) {
    const double x = rng.uniform(0.0, 0.05), y = rng.uniform(0.0, 0.05);
    in +=
        f.deposit_band(x, y, x + rng.uniform(-0.01, 0.01), y - rng.uniform(0.0, 0.01),
                       rng.uniform(0.0002, 0.003), rng.uniform(0.0, 1e-5), rng.uniform(0.0, 1e-9));
    if (k % 3 == 0) {  // a drop's pass: takes what is there, leaves its own film or a rivulet
      if (k % 2 == 0) {
        const double extra = rng.uniform(0.0, 1e-9);
        const FilmLayer::Swept s = f.pass_on_band(x, y, x, y - 0.01, 0.001, 0.0008, extra);
        EXPECT_LE(s.laid_m3, s.taken_m3 + extra * (1 + 1e-12));
        out += s.taken_m3 - s.laid_m3;
      } else {
        const FilmLayer::Swept s =
            f.sweep_band(x, y, x, y - 0.01, 0.001, rng.uniform(0.0, 2e-5), rng.uniform(0.0, 1e-9));
        EXPECT_LE(s.laid_m3, 1e-9);
        out += s.taken_m3 - s.laid_m3;
      }
    }
    if (k % 50 == 0) out += f.evaporate(2e-7);
  }
  EXPECT_GT(in, 0);
  EXPECT_NEAR(f.volume_m3(), in - out, 1e-14 * in);
  EXPECT_EQ(f.volume_m3(), f.summed_volume_m3());
  out += f.evaporate(1.0);  // everything
  EXPECT_EQ(f.volume_m3(), 0);
  EXPECT_EQ(f.stored_texels(), 0u);
  EXPECT_NEAR(in, out, 1e-12 * in);
}

TEST(FilmLayer, SampleIsBilinearBetweenTexelCentres) {
  FilmLayer f(0.004, 0.004, 0.001);
  f.add_at(0.0015, 0.0015, 2e-12);  // texel (1, 1): 2 um
  double dx = 0, dy = 0;
  EXPECT_NEAR(f.sample(0.0015, 0.0015), 2e-6, 1e-12);
  EXPECT_NEAR(f.sample(0.002, 0.0015, &dx, &dy), 1e-6, 1e-12);  // halfway to texel (2, 1)
  EXPECT_NEAR(dx, -2e-6 / 0.001, 1e-9);
  EXPECT_NEAR(f.sample(0.0015, 0.001, &dx, &dy), 1e-6, 1e-12);  // halfway to texel (1, 0)
  EXPECT_NEAR(dy, 2e-6 / 0.001, 1e-9);
}

// Issue figure: <= 8 bytes per wet texel plus <= 25 % tile overhead, on a 1 m^2 pane at
// 0.25 mm (16 M texels) where 400 meandering trails 2-6 mm wide run down from random places
// (a wet fraction of about a quarter, a rainy window's).
TEST(FilmLayer, MemoryFollowsTheWetAreaOnAMetreSquarePane) {
  FilmLayer f(1.0, 1.0, 0.00025);
  core::Rng rng({7, 0, 0, 0, core::RngPurpose::User});
  for (int t = 0; t < 400; ++t) {
    double x = rng.uniform(0.0, 1.0), y = rng.uniform(0.3, 1.0);
    const double half_w = rng.uniform(0.001, 0.003);
    const double end = rng.uniform(0.0, y);
    while (y > end) {
      const double nx = x + rng.uniform(-0.002, 0.002), ny = y - 0.004;
      f.deposit_band(x, y, nx, ny, half_w, 10e-6, 1.0);
      x = nx;
      y = ny;
    }
  }
  const double wet = static_cast<double>(f.wet_texels());
  const double texels = static_cast<double>(f.cols()) * f.rows();
  EXPECT_GT(wet / texels, 0.1);
  EXPECT_LT(wet / texels, 0.5);
  EXPECT_LE(static_cast<double>(f.memory_bytes()), 8 * wet * 1.25)
      << "wet fraction " << wet / texels << ", " << f.memory_bytes() / wet
      << " bytes per wet texel";
  RecordProperty("bytes_per_wet_texel", std::to_string(f.memory_bytes() / wet));
  RecordProperty("wet_fraction", std::to_string(wet / texels));
}

}  // namespace
}  // namespace rivulet::sim
