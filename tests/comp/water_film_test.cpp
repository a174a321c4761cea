// The water film as a thin refracting layer (water_film.h), checked against the thin-prism
// deviation and the scatter formula worked out here, through the whole compositor.
#include "rivulet/comp/water_film.h"

#include <cmath>
#include <cstring>
#include <vector>

#include <gtest/gtest.h>

#include "comp/comp_fixtures.h"
#include "rivulet/comp/compositor.h"
#include "rivulet/comp/optics/refract_optics.h"
#include "rivulet/comp/trails.h"

namespace rivulet::comp {
namespace {

using testing::add_cap;
using testing::glass;
using testing::gradient_plate;

// A 0.4 m x 0.2 m pane seen by a 400 x 200 frame (1 mm a pixel) on the default 35 mm lens and
// 36 mm back, so the pane is D = 0.4 * 35 / 36 m from the camera; the plate 10 m away.
constexpr double kPaneDistanceM = 0.4 * 35.0 / 36.0;
constexpr double kMetresPerPx = 1e-3;
constexpr double kPlateDistanceM = 10.0;
// The thin-prism deviation (n - 1) g for a film slope g, in pixels of the frame.
double expected_shift_px(double slope) {
  return (1.333 - 1.0) * slope * (kPaneDistanceM / kMetresPerPx) *
         (1.0 - kPaneDistanceM / kPlateDistanceM);
}
// 1 - (2 pi (n - 1) s / lambda)^2, s = 1 % of h, h = wetness x 10 um, lambda = 550 nm.
double expected_transmittance(double wetness) {
  const double s = 0.01 * wetness * 10e-6;
  const double a = 2 * M_PI * 0.333 * s / 550e-9;
  return 1.0 - a * a;
}

struct FilmFrame {
  io::Plate plate = gradient_plate(400, 200);
  WaterField water{400, 200, 0.4, 0.2};
  PaneGeometry geometry{400, 200, glass(0.4, 0.2), CameraSpec{}};
  LookSettings look;
  LayerSet layers;

  FilmFrame() {
    look.film_blur_px = 0;
    look.film_distort_px = 0;
    look.plate_distance_m = kPlateDistanceM;
  }
  // Film of wetness `wet` and slope (gx, gy) over texels [i0, i1) x [j0, j1).
  void film(int i0, int i1, int j0, int j1, float wet, float gx, float gy) {
    for (int j = j0; j < j1; ++j) {
      for (int i = i0; i < i1; ++i) {
        const std::size_t k = water.index(i, j);
        water.wetness[k] = wet;
        water.film_gx[k] = gx;
        water.film_gy[k] = gy;
      }
    }
  }
  CompResult run() const {
    const RefractOptics optics(OpticsContext{geometry, water, {}});
    return composite_frame(plate, water, geometry, optics, look, layers);
  }
};

TEST(WaterFilm, ScatterFollowsTheTotalIntegratedScatter) {
  EXPECT_NEAR(film_transmittance(1.0f, 1.0), expected_transmittance(1.0), 1e-6);
  EXPECT_NEAR(film_transmittance(0.5f, 1.0), expected_transmittance(0.5), 1e-6);
  EXPECT_NEAR(film_transmittance(1.0f, 2.0), 1.0 - 2.0 * (1.0 - expected_transmittance(1.0)), 1e-6);
  EXPECT_EQ(film_transmittance(0.0f, 1.0), 1.0f);
  EXPECT_EQ(film_transmittance(1.0f, 100.0), 0.0f);
}

TEST(WaterFilm, PixelsPerRadianFollowTheSceneBeyondThePane) {
  const PaneGeometry g{400, 200, glass(0.4, 0.2), CameraSpec{}};
  EXPECT_NEAR(g.pane_distance_m(), kPaneDistanceM, 1e-9);
  EXPECT_NEAR(film_px_per_radian(g, kPlateDistanceM) * 0.333 * 0.01, expected_shift_px(0.01), 1e-9);
}

TEST(WaterFilm, AWedgeShiftsAndDarkensThePlateByThePrismFormula) {
  // A film of wetness 0.5 rising 0.02 m per metre to the right and 0.01 upwards: the view moves
  // towards the thicker water, right and up, by (n - 1) g (D / p) (1 - D / L) pixels.
  FilmFrame f;
  f.film(100, 300, 50, 150, 0.5f, 0.02f, 0.01f);
  const CompResult r = f.run();
  const double dx = expected_shift_px(0.02), dy = expected_shift_px(0.01);
  ASSERT_GT(dx, 2.4);  // 2.49 px: a visible shift
  const double t = expected_transmittance(0.5);
  for (const auto& [x, y] : {std::pair{200, 100}, std::pair{150, 80}, std::pair{260, 130}}) {
    const float* p = r.beauty.pixel(x, y);
    EXPECT_NEAR(p[0], t * (x + 0.5 + dx) / 400, 2e-5) << x << "," << y;
    EXPECT_NEAR(p[1], t * (y + 0.5 - dy) / 200, 2e-5) << x << "," << y;
    EXPECT_NEAR(p[2], t * 0.25, 1e-6);
    EXPECT_FLOAT_EQ(p[3], 1.0f);
  }
  // --film-strength 2 doubles the deviation and the scatter.
  f.look.film_strength = 2;
  const CompResult doubled = f.run();
  const float* p = doubled.beauty.pixel(200, 100);
  const double t2 = 1.0 - 2 * (1.0 - t);
  EXPECT_NEAR(p[0], t2 * (200.5 + 2 * dx) / 400, 2e-5);
  // Beside the film the plate is untouched.
  EXPECT_EQ(r.beauty.pixel(50, 100)[0], f.plate.pixel(50, 100)[0]);
}

TEST(WaterFilm, AUniformFilmDarkensAndBlursInPlace) {
  // A flat film of uniform thickness does not move the view: on a linear plate its blur keeps
  // every value, and the scatter takes 14.5 % of the light of a fully wet film.
  FilmFrame f;
  f.film(100, 300, 50, 150, 1.0f, 0.0f, 0.0f);
  f.look.film_blur_px = 6;
  const CompResult r = f.run();
  const double t = expected_transmittance(1.0);
  for (const auto& [x, y] : {std::pair{200, 100}, std::pair{130, 70}}) {
    EXPECT_NEAR(r.beauty.pixel(x, y)[0], t * (x + 0.5) / 400, 2e-4) << x << "," << y;
    EXPECT_NEAR(r.beauty.pixel(x, y)[1], t * (y + 0.5) / 200, 4e-4) << x << "," << y;
  }
}

TEST(WaterFilm, AFilmFreePaneIsThePlate) {
  // Film planes present but nothing wet, and a wet film at strength, blur and ripple 0.
  FilmFrame f;
  f.look.film_blur_px = 6;
  f.look.film_distort_px = 2;
  const CompResult dry = f.run();
  EXPECT_EQ(0, std::memcmp(dry.beauty.rgba.data(), f.plate.rgba.data(),
                           f.plate.rgba.size() * sizeof(float)));
  f.film(100, 300, 50, 150, 1.0f, 0.02f, 0.0f);
  f.look = LookSettings{};
  f.look.film_strength = f.look.film_blur_px = f.look.film_distort_px = 0;
  const CompResult off = f.run();
  EXPECT_EQ(0, std::memcmp(off.beauty.rgba.data(), f.plate.rgba.data(),
                           f.plate.rgba.size() * sizeof(float)));
}

// The AOV planes of a WaterField (the caps of add_cap) with a film of wetness `wet` and flat
// normals wherever no cap is.
field::AovFrame aov_of(const WaterField& w, float wet) {
  using C = field::AovChannel;
  field::AovFrame f;
  f.width = w.width();
  f.height = w.height();
  f.plane(C::Mask) = w.coverage;
  f.plane(C::Thickness) = w.thickness_m;
  f.plane(C::NormalX) = w.nx;
  f.plane(C::NormalY) = w.ny;
  f.plane(C::NormalZ) = w.nz;
  f.plane(C::Wetness).assign(w.coverage.size(), wet);
  for (std::size_t k = 0; k < w.nz.size(); ++k) {
    if (!(w.coverage[k] > 0)) f.plane(C::NormalZ)[k] = -1;
  }
  return f;
}

TEST(WaterFilm, AnOldCapLeavesNoRefractingCopyWithoutTrails) {
  // Frame 1: a cap at x = 0.1 m; frame 2: the cap has run to x = 0.3 m, and the glass it left is
  // wet (a flat film of wetness 0.4). Without trails frame 2 shows only the film where the cap
  // was; with --trails 2 the thesis's blend still lays the old cap there.
  WaterField first(400, 200, 0.4, 0.2), second(400, 200, 0.4, 0.2);
  add_cap(first, 0.1, 0.1, 0.02, 60, sim::DropsSide::Far);
  add_cap(second, 0.3, 0.1, 0.02, 60, sim::DropsSide::Far);
  const field::AovFrame old_frame = aov_of(first, 0.4f);
  FilmFrame f;
  f.water = blend_water(aov_of(second, 0.4f), {&old_frame}, TrailOptions{1, 0.5}, 0.4, 0.2);
  const CompResult plain = f.run();
  const double t = expected_transmittance(0.4);
  for (const auto& [x, y] : {std::pair{100, 100}, std::pair{90, 95}, std::pair{112, 108}}) {
    EXPECT_NEAR(plain.beauty.pixel(x, y)[0], t * (x + 0.5) / 400, 2e-5) << x << "," << y;
    EXPECT_NEAR(plain.beauty.pixel(x, y)[1], t * (y + 0.5) / 200, 2e-5) << x << "," << y;
  }
  f.water = blend_water(aov_of(second, 0.4f), {&old_frame}, TrailOptions{2, 0.5}, 0.4, 0.2);
  const CompResult blended = f.run();
  // Through the old cap at half strength the gradient is inverted about x = 100 px.
  EXPECT_GT(std::abs(blended.beauty.pixel(90, 100)[0] - plain.beauty.pixel(90, 100)[0]), 0.01);
  EXPECT_GT(blended.beauty.pixel(90, 100)[0], blended.beauty.pixel(110, 100)[0]);
  // The current cap is the same either way.
  EXPECT_EQ(blended.beauty.pixel(300, 100)[0], plain.beauty.pixel(300, 100)[0]);
}

TEST(WaterFilm, TheFilmSlopeIsTheCurrentFramesWhateverTheTrails) {
  // The film's slope comes from the current frame's normals where no drop is: -N.x / |N.z|.
  using C = field::AovChannel;
  WaterField dry(4, 1, 0.004, 0.001);
  field::AovFrame cur = aov_of(dry, 0.5f), old = aov_of(dry, 0.0f);
  const float nx = -0.02f / std::sqrt(1.0f + 0.0004f), nz = -1.0f / std::sqrt(1.0f + 0.0004f);
  cur.plane(C::NormalX).assign(4, nx);
  cur.plane(C::NormalZ).assign(4, nz);
  cur.plane(C::Mask)[3] = 1.0f;  // a drop on texel 3: no film slope there
  old.plane(C::Mask).assign(4, 1.0f);
  old.plane(C::NormalX).assign(4, 0.5f);
  const WaterField w = blend_water(std::move(cur), {&old}, TrailOptions{2, 0.5}, 0.004, 0.001);
  EXPECT_NEAR(w.at(0, 0).film_gx, 0.02f, 1e-6);
  EXPECT_NEAR(w.at(2, 0).film_gy, 0.0f, 1e-6);
  EXPECT_EQ(w.at(3, 0).film_gx, 0.0f);
  EXPECT_GT(w.at(0, 0).trail, 0.0f);  // the old drop is blended in, as the thesis does
}

}  // namespace
}  // namespace rivulet::comp
