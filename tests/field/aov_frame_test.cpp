// Tests of the AOV rasteriser against the conventions of DESIGN.md ("Units and coordinates",
// "Per-frame outputs") and hand-computed cap geometry.
#include "rivulet/field/aov_frame.h"

#include <cmath>

#include <gtest/gtest.h>

#include "sim/droplet_fixtures.h"

#include "rivulet/sim/cap.h"
#include "rivulet/sim/contact_line.h"

namespace rivulet::field {
namespace {

constexpr double kPi = 3.14159265358979323846;

using rivulet::testing::drop_at;

double plane_sum(const AovFrame& f, AovChannel c) {
  double s = 0;
  for (float v : f.plane(c)) s += v;
  return s;
}

// A 0.1 m square pane at 0.25 mm pixels; a 10 uL drop near the top-left corner, moving.
class SingleDrop : public ::testing::TestWithParam<sim::DropsSide> {
 protected:
  const RasterSpec raster{400, 400, 0.1, 0.1};
  // Column 40 has its centre at x = 10.125 mm; row 40 at y = 100 - 10.125 mm.
  const double x0 = 0.010125, y0 = 0.089875;
  std::vector<sim::Droplet> drops = {drop_at(x0, y0, 10.0, 60.0)};
  sim::SurfaceGrid grid{10, 10, 0.1, 0.1};
  sim::FilmLayer film{0.1, 0.1, 0.01};  // 10 x 10 texels of 10 mm

  void SetUp() override {
    drops[0].vx_m_s = 0.012;
    drops[0].vy_m_s = -0.024;
  }
  AovFrame render() const {
    const HeightField field(drops, &film);
    AovOptions o;
    o.face = GetParam();
    o.fps = 24;
    return rasterise_aovs(field, &grid, raster, o);
  }
};

TEST_P(SingleDrop, AppearsTopLeftInEveryAov) {
  const AovFrame f = render();
  const double side = GetParam() == sim::DropsSide::Near ? 1 : -1;
  const sim::Cap cap = sim::cap_from_volume(10e-9, kPi / 3);
  EXPECT_FLOAT_EQ(f.at(AovChannel::Thickness, 40, 40), static_cast<float>(cap.height_m));
  EXPECT_FLOAT_EQ(f.at(AovChannel::Mask, 40, 40), 1.0f);
  EXPECT_FLOAT_EQ(f.at(AovChannel::NormalZ, 40, 40), static_cast<float>(side));
  EXPECT_NEAR(f.at(AovChannel::Mass, 40, 40), 998.2 * 10e-9, 1e-12);
  // 12 mm/s right over 1/24 s is 0.5 mm = 2 px; 24 mm/s down is 4 px, v up so -4.
  EXPECT_FLOAT_EQ(f.at(AovChannel::ForwardU, 40, 40), 2.0f);
  EXPECT_FLOAT_EQ(f.at(AovChannel::ForwardV, 40, 40), -4.0f);
  // Nothing at the mirrored positions (a flipped or transposed raster would show there).
  for (auto [i, j] : {std::pair{359, 40}, std::pair{40, 359}, std::pair{359, 359}}) {
    EXPECT_EQ(f.at(AovChannel::Mask, i, j), 0.0f);
    EXPECT_EQ(f.at(AovChannel::Thickness, i, j), 0.0f);
    EXPECT_EQ(f.at(AovChannel::Mass, i, j), 0.0f);
    EXPECT_EQ(f.at(AovChannel::NormalZ, i, j), static_cast<float>(side));
  }
  // The footprint: mask reaches just inside the base radius a and no further.
  const int a_px = static_cast<int>(cap.base_radius_m / 0.00025);
  EXPECT_GT(f.at(AovChannel::Mask, 40 + a_px - 2, 40), 0.0f);
  EXPECT_EQ(f.at(AovChannel::Mask, 40 + a_px + 1, 40), 0.0f);
  EXPECT_EQ(f.at(AovChannel::Thickness, 40, 40 + a_px + 1), 0.0f);
}

TEST_P(SingleDrop, ThicknessIntegratesToTheVolumePlusFilm) {
  for (int k = 0; k < 100; ++k)
    film.add_at(0.01 * (k % 10) + 0.005, 0.01 * (k / 10) + 0.005, 1e-4 * 2e-6 * (k % 3));
  const AovFrame f = render();
  const double pixel_area = 0.00025 * 0.00025;
  const double water = plane_sum(f, AovChannel::Thickness) * pixel_area;
  const double expect = 10e-9 + film.volume_m3();
  EXPECT_NEAR(water, expect, 0.005 * expect);
}

// Any contact line holds the drop's volume: a running drop's stretched, cornered footprint and a
// resting drop's pinned outline integrate to it within 1 % (the bound) at 0.25 mm pixels.
TEST_P(SingleDrop, AShapedDropsThicknessIntegratesToItsVolume) {
  const sim::ShapeAngles glass = sim::shape_angles(70 * kPi / 180, 50 * kPi / 180, kPi / 3);
  for (int k = 0; k < 2; ++k) {
    sim::ContactLine shape = sim::running_shape(1.6 * glass.corner_ca, 0.6, -0.8, glass);
    if (k == 1) shape = sim::resting_shape(sim::ContactLine{}, glass, 0.5, 0.3);
    drops[0].shape = shape;
    drops[0].x_m = 0.05;
    drops[0].y_m = 0.05;
    const AovFrame f = render();
    const double water = plane_sum(f, AovChannel::Thickness) * 0.00025 * 0.00025;
    EXPECT_NEAR(water, 10e-9, 0.01 * 10e-9) << (k ? "pinned" : "running");
    EXPECT_NEAR(water, 10e-9, 0.002 * 10e-9) << (k ? "pinned" : "running");
  }
}

TEST_P(SingleDrop, NormalsAreUnitAndPointOutwards) {
  const AovFrame f = render();
  const double side = GetParam() == sim::DropsSide::Near ? 1 : -1;
  for (int j = 0; j < raster.height; ++j)
    for (int i = 0; i < raster.width; ++i) {
      const double nx = f.at(AovChannel::NormalX, i, j), ny = f.at(AovChannel::NormalY, i, j),
                   nz = f.at(AovChannel::NormalZ, i, j);
      ASSERT_NEAR(nx * nx + ny * ny + nz * nz, 1.0, 1e-5) << i << "," << j;
      ASSERT_GT(nz * side, 0.0);
      // Away from the drop's centre in the pane plane (y up: row index grows downwards).
      const double dx = raster.x_of_col(i) - x0, dy = raster.y_of_row(j) - y0;
      ASSERT_GE(nx * dx + ny * dy, -1e-9) << i << "," << j;
    }
  // On the rim the surface is tilted by the contact angle: N.X = sin(60 deg) on the right.
  const sim::Cap cap = sim::cap_from_volume(10e-9, kPi / 3);
  const HeightField field(drops, nullptr);
  AovOptions o;
  o.face = GetParam();
  const RasterSpec fine{1, 1, 2 * (x0 + 0.999 * cap.base_radius_m), 2 * y0};
  const AovFrame rim = rasterise_aovs(field, &grid, fine, o);
  EXPECT_NEAR(rim.at(AovChannel::NormalX, 0, 0), std::sin(kPi / 3), 0.01);
  EXPECT_NEAR(rim.at(AovChannel::NormalZ, 0, 0), side * std::cos(kPi / 3), 0.01);
}

INSTANTIATE_TEST_SUITE_P(BothFaces, SingleDrop,
                         ::testing::Values(sim::DropsSide::Far, sim::DropsSide::Near),
                         [](const auto& param_info) {
                           return param_info.param == sim::DropsSide::Near ? "near" : "far";
                         });

TEST(AovFrame, TwoCloseDropsAreOneShapeInMaskAndThickness) {
  const double theta = 60, vol = 5.0;
  const double a = sim::cap_from_volume(vol * 1e-9, theta * kPi / 180).base_radius_m;
  const RasterSpec raster{800, 200, 0.04, 0.01};  // 50 um pixels; row 100 centre at y = 4.975 mm
  const double y = raster.y_of_row(100);
  const double x1 = 0.01, x2 = x1 + 2.2 * a;  // rims 0.2 a apart
  const std::vector<sim::Droplet> drops = {drop_at(x1, y, vol, theta), drop_at(x2, y, vol, theta)};
  const HeightField field(drops, nullptr);
  const AovFrame f = rasterise_aovs(field, nullptr, raster, {});
  const int c1 = static_cast<int>(raster.col_of_x(x1)), c2 = static_cast<int>(raster.col_of_x(x2));
  for (int i = c1; i <= c2; ++i) {
    EXPECT_GT(f.at(AovChannel::Thickness, i, 100), 0.0f) << i;
    EXPECT_GT(f.at(AovChannel::Mask, i, 100), 0.5f) << i;
  }
  // Rims 1.0 a apart stay two shapes.
  const std::vector<sim::Droplet> apart = {drop_at(x1, y, vol, theta),
                                           drop_at(x1 + 3 * a, y, vol, theta)};
  const HeightField field2(apart, nullptr);
  const AovFrame g = rasterise_aovs(field2, nullptr, raster, {});
  const int mid = static_cast<int>(raster.col_of_x(x1 + 1.5 * a));
  EXPECT_EQ(g.at(AovChannel::Mask, mid, 100), 0.0f);
  EXPECT_EQ(g.at(AovChannel::Thickness, mid, 100), 0.0f);
}

TEST(AovFrame, DropIdIsThatOfTheDropMassPicks) {
  // Two touching drops of 8 and 3 uL with ids 41 and 7: everywhere water is, id.Y is the id of
  // the drop whose mass mass.Y holds (the one whose cap is highest there); 0 where dry.
  const double theta = 60;
  const double a = sim::cap_from_volume(8e-9, theta * kPi / 180).base_radius_m;
  const RasterSpec raster{400, 100, 0.04, 0.01};
  const double y = raster.y_of_row(50), x1 = 0.01;
  std::vector<sim::Droplet> drops = {drop_at(x1, y, 8.0, theta),
                                     drop_at(x1 + 1.6 * a, y, 3.0, theta)};
  drops[0].id = 41;
  drops[1].id = 7;
  const HeightField field(drops, nullptr);
  const AovFrame f = rasterise_aovs(field, nullptr, raster, {});
  EXPECT_EQ(f.at(AovChannel::DropId, static_cast<int>(raster.col_of_x(x1)), 50), 41.0f);
  EXPECT_EQ(f.at(AovChannel::DropId, static_cast<int>(raster.col_of_x(x1 + 1.6 * a)), 50), 7.0f);
  int wet = 0;
  for (int j = 0; j < raster.height; ++j) {
    for (int i = 0; i < raster.width; ++i) {
      const float id = f.at(AovChannel::DropId, i, j), mass = f.at(AovChannel::Mass, i, j);
      if (mass == 0.0f) {
        EXPECT_EQ(id, 0.0f);
        continue;
      }
      ++wet;
      EXPECT_EQ(id, mass > static_cast<float>(998.2 * 5e-9) ? 41.0f : 7.0f) << i << "," << j;
    }
  }
  EXPECT_GT(wet, 100);
}

TEST(AovFrame, WetnessFromTheFilmAffinityFromTheGrid) {
  sim::SurfaceGrid grid(2, 2, 0.02, 0.02);
  grid.affinity = {0.1f, 0.2f, 0.3f, 0.4f};
  sim::FilmLayer film(0.02, 0.02, 0.01);  // 2 x 2 texels of 10 mm
  const double area = 1e-4;
  film.add_at(0.005, 0.005, 20e-6 * area);  // bottom-left
  film.add_at(0.015, 0.005, 5e-6 * area);   // bottom-right
  film.add_at(0.015, 0.015, 5e-6 * area);   // top-right
  const std::vector<sim::Droplet> none;
  const HeightField field(none, &film);
  const RasterSpec raster{4, 4, 0.02, 0.02};
  AovOptions o;
  o.wetness_reference_m = 10e-6;
  const AovFrame f = rasterise_aovs(field, &grid, raster, o);
  // Pixel (0, 3) is bottom-left: its cell is (0, 0); pixel (0, 0) is top-left: cell (0, 1).
  EXPECT_FLOAT_EQ(f.at(AovChannel::Affinity, 0, 3), 0.1f);
  EXPECT_FLOAT_EQ(f.at(AovChannel::Affinity, 0, 0), 0.3f);
  EXPECT_FLOAT_EQ(f.at(AovChannel::Affinity, 3, 0), 0.4f);
  EXPECT_FLOAT_EQ(f.at(AovChannel::Wetness, 0, 3), 1.0f);  // 20 um over 10 um, clamped
  EXPECT_FLOAT_EQ(f.at(AovChannel::Wetness, 0, 0), 0.0f);
  EXPECT_FLOAT_EQ(f.at(AovChannel::Wetness, 3, 0), 0.5f);
  EXPECT_FLOAT_EQ(f.at(AovChannel::Mask, 0, 3), 0.0f);
  EXPECT_FLOAT_EQ(f.at(AovChannel::Thickness, 3, 0), 5e-6f);
}

}  // namespace
}  // namespace rivulet::field
