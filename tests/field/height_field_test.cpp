// Tests of the water height field against the spherical-cap formulas (DESIGN.md "Simulation
// model") and the smooth-union and film rules stated in height_field.h.
#include "rivulet/field/height_field.h"

#include <cmath>

#include <gtest/gtest.h>

#include "sim/droplet_fixtures.h"

#include "rivulet/sim/cap.h"

namespace rivulet::field {
namespace {

constexpr double kPi = 3.14159265358979323846;

using rivulet::testing::drop_at;

// Midpoint-rule integral of f over [x0,x1]x[y0,y1] with n x n samples.
template <class F>
double integrate(F f, double x0, double y0, double x1, double y1, int n) {
  const double dx = (x1 - x0) / n, dy = (y1 - y0) / n;
  double s = 0;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) s += f(x0 + (i + 0.5) * dx, y0 + (j + 0.5) * dy);
  return s * dx * dy;
}

TEST(HeightField, SingleDropIsItsExactCap) {
  const std::vector<sim::Droplet> drops = {drop_at(0.05, 0.04, 10.0, 60.0)};
  const HeightField field(drops, nullptr);
  // Hand-worked cap: h = a tan(30 deg), V = pi h (3a^2 + h^2)/6 = 10 uL.
  const double t = std::tan(kPi / 6);
  const double a = std::cbrt(10e-9 * 6 / (kPi * t * (3 + t * t)));
  EXPECT_NEAR(field.water_height_m(0.05, 0.04), a * t, 1e-12);
  const double R = a / std::sin(kPi / 3);
  for (double r : {0.2 * a, 0.5 * a, 0.9 * a, 0.99 * a}) {
    const double expect = std::sqrt(R * R - r * r) - (R - a * t);
    EXPECT_NEAR(field.water_height_m(0.05 + r, 0.04), expect, 1e-12) << r / a;
    EXPECT_NEAR(field.water_height_m(0.05, 0.04 - r), expect, 1e-12) << r / a;
  }
  EXPECT_EQ(field.water_height_m(0.05 + 1.01 * a, 0.04), 0.0);
  EXPECT_EQ(field.sample(0.05, 0.04).drop, 0);
  EXPECT_EQ(field.sample(0.09, 0.04).drop, -1);
  const double v = integrate([&](double x, double y) { return field.water_height_m(x, y); },
                             0.05 - 1.2 * a, 0.04 - 1.2 * a, 0.05 + 1.2 * a, 0.04 + 1.2 * a, 600);
  EXPECT_NEAR(v, 10e-9, 0.002 * 10e-9);
}

TEST(HeightField, GradientMatchesFiniteDifferences) {
  const std::vector<sim::Droplet> drops = {drop_at(0.05, 0.05, 5.0, 50.0),
                                           drop_at(0.0545, 0.0505, 4.0, 70.0)};
  const HeightField field(drops, nullptr);
  const double e = 1e-8;
  for (double x = 0.047; x < 0.057; x += 0.0007) {
    const WaterSample s = field.sample(x, 0.0503);
    if (s.cap_field_m <= 1e-6) continue;
    const double fx =
        (field.water_height_m(x + e, 0.0503) - field.water_height_m(x - e, 0.0503)) / (2 * e);
    const double fy =
        (field.water_height_m(x, 0.0503 + e) - field.water_height_m(x, 0.0503 - e)) / (2 * e);
    EXPECT_NEAR(s.height_dx(), fx, 1e-5) << x;
    EXPECT_NEAR(s.height_dy(), fy, 1e-5) << x;
  }
}

TEST(HeightField, CloseDropsJoinFarDropsDoNot) {
  const double theta = 60.0, vol = 3.0;
  const double a = sim::cap_from_volume(vol * 1e-9, theta * kPi / 180).base_radius_m;
  for (double gap : {0.2, 1.0}) {
    const double x1 = 0.05, x2 = x1 + 2 * a + gap * a;
    const std::vector<sim::Droplet> drops = {drop_at(x1, 0.05, vol, theta),
                                             drop_at(x2, 0.05, vol, theta)};
    const HeightField field(drops, nullptr);
    const double mid = field.water_height_m(0.5 * (x1 + x2), 0.05);
    if (gap < 0.5) {
      // Every point on the segment between the centres is wet: one joined shape.
      for (double x = x1; x <= x2; x += a / 50) EXPECT_GT(field.water_height_m(x, 0.05), 0.0) << x;
      EXPECT_GT(mid, 0.01 * a);
    } else {
      EXPECT_EQ(mid, 0.0);
      // Far apart, each keeps its exact cap.
      EXPECT_NEAR(field.water_height_m(x1, 0.05), a * std::tan(theta * kPi / 360), 1e-12);
    }
  }
}

TEST(HeightField, FilmIsBilinearAndKeepsItsVolume) {
  sim::FilmLayer film(0.08, 0.06, 0.02);  // 4 x 3 texels of 20 mm
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 4; ++i)
      film.add_at(0.02 * i + 0.01, 0.02 * j + 0.01, 4e-4 * 1e-6 * (1 + (j * 4 + i) % 5));
  const std::vector<sim::Droplet> none;
  const HeightField field(none, &film);
  // At a texel centre the film is the texel's value (row 0 at the bottom).
  EXPECT_NEAR(field.water_height_m(0.03, 0.01), film.at(1, 0), 1e-15);
  EXPECT_NEAR(field.water_height_m(0.05, 0.05), film.at(2, 2), 1e-15);
  EXPECT_NEAR(film.at(2, 2), 1e-6 * (1 + 10 % 5), 1e-12);
  // Halfway between two centres, the mean.
  EXPECT_NEAR(field.water_height_m(0.04, 0.01), 0.5 * (film.at(1, 0) + film.at(2, 0)), 1e-12);
  const double v = integrate([&](double x, double y) { return field.water_height_m(x, y); }, 0, 0,
                             0.08, 0.06, 400);
  EXPECT_NEAR(v, film.volume_m3(), 1e-3 * film.volume_m3());
}

TEST(HeightField, RasterPutsATopLeftDropTopLeft) {
  // Column 5 of 2 mm pixels has its centre at x = 11 mm; row 5 from the top at y = 100 - 11 mm.
  const std::vector<sim::Droplet> drops = {drop_at(0.011, 0.089, 2.0, 60.0)};
  const HeightField field(drops, nullptr);
  const RasterSpec raster{100, 50, 0.2, 0.1};
  const std::vector<float> h = rasterise_water_height(field, raster);
  std::size_t best = 0;
  for (std::size_t k = 0; k < h.size(); ++k)
    if (h[k] > h[best]) best = k;
  EXPECT_EQ(best % 100, 5u);
  EXPECT_EQ(best / 100, 5u);
  const sim::Cap cap = sim::cap_from_volume(2e-9, kPi / 3);
  EXPECT_FLOAT_EQ(h[best], static_cast<float>(cap.height_m));
}

}  // namespace
}  // namespace rivulet::field
