// `--mode distort`: dry glass and flat water see their own pixel; on water of constant slope the
// lookup moves by the thin-prism deviation (n_water - 1)·grad h in radians, times the pixels per
// radian at the pane distance D (35 mm lens on a 36 mm back, pane 4 cm wide on 200 px:
// D = 35/36 · 0.04 m, 0.2 mm a pixel); flat water reflects R0 = ((n - 1)/(n + 1))^2.
#include "rivulet/comp/optics/distort_optics.h"

#include <cmath>

#include <gtest/gtest.h>

#include "comp/comp_fixtures.h"
#include "rivulet/comp/optics/refract_optics.h"

namespace rivulet::comp {
namespace {

using testing::add_cap;
using testing::glass;

struct Scene {
  WaterField water{200, 100, 0.04, 0.02};
  PaneGeometry geometry{200, 100, glass(0.04, 0.02), CameraSpec{}};
  OpticsSettings settings;
  Scene() { settings.distort_noise_px = 0; }
  void flood(float nx, float nz, float thickness_m) {
    for (int j = 0; j < water.height(); ++j) {
      for (int i = 0; i < water.width(); ++i) {
        WaterTexel t;
        t.coverage = 1;
        t.thickness_m = thickness_m;
        t.nx = nx;
        t.nz = nz;
        water.set(i, j, t);
      }
    }
  }
};

TEST(DistortOptics, DryGlassSeesItsOwnPixel) {
  Scene s;
  const DistortOptics optics(OpticsContext{s.geometry, s.water, s.settings});
  const DropSample d = optics.trace(37.5, 81.5);
  EXPECT_FALSE(d.wet);
  EXPECT_EQ(d.sample_px.x, 37.5);
  EXPECT_EQ(d.sample_px.y, 81.5);
}

TEST(DistortOptics, FlatWaterSeesItsPixelAndReflectsR0) {
  Scene s;
  s.flood(0, 1, 1e-3f);
  const DistortOptics optics(OpticsContext{s.geometry, s.water, s.settings});
  const DropSample d = optics.trace(100.5, 50.5);
  ASSERT_TRUE(d.wet);
  EXPECT_NEAR(d.sample_px.x, 100.5, 1e-9);
  EXPECT_NEAR(d.sample_px.y, 50.5, 1e-9);
  const double r0 = std::pow((1.333 - 1) / (1.333 + 1), 2);  // 0.02037
  EXPECT_NEAR(d.reflectance, r0, 1e-6);
  EXPECT_NEAR(d.transmittance, 1 - r0, 1e-6);
}

TEST(DistortOptics, ConstantSlopeMovesTheLookupByThePrismDeviation) {
  Scene s;
  s.flood(0.28f, 0.96f, 1e-3f);  // grad h = -nx/nz along x
  const DistortOptics optics(OpticsContext{s.geometry, s.water, s.settings});
  const double distance_m = 35.0 / 36.0 * 0.04, px_per_radian = distance_m / 0.2e-3;
  const double expected_px = -(0.28 / 0.96) * 0.333 * px_per_radian;  // about -18.9
  const DropSample d = optics.trace(100.5, 50.5);
  EXPECT_NEAR(d.sample_px.x - 100.5, expected_px, 1e-4);
  EXPECT_NEAR(d.sample_px.y - 50.5, 0.0, 1e-9);
}

TEST(DistortOptics, LensOffsetHasTheSignOfRefraction) {
  Scene s;
  add_cap(s.water, 0.02, 0.01, 0.004, 40, sim::DropsSide::Far);
  const DistortOptics distort(OpticsContext{s.geometry, s.water, s.settings});
  const RefractOptics refract(OpticsContext{s.geometry, s.water, s.settings});
  for (const double px : {92.5, 107.5}) {
    const double a = distort.trace(px, 50.5).sample_px.x - px;
    const double b = refract.trace(px, 50.5).sample_px.x - px;
    EXPECT_GT(a * b, 0) << px;
  }
}

}  // namespace
}  // namespace rivulet::comp
