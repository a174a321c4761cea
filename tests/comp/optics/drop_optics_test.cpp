// The optics interface's shared pieces: mode names, the camera ray through a pixel (it meets the
// near face under the pixel and projects back onto it), the highlight lobe cos^shininess, a ray
// leaving water for air by Snell's law (and kept past the critical angle, 1/1.333), and the
// analytic-mode factory.
#include "rivulet/comp/optics/drop_optics.h"

#include <cmath>

#include <gtest/gtest.h>

#include "comp/comp_fixtures.h"
#include "error_text.h"
#include "rivulet/core/error.h"

namespace rivulet::comp {
namespace {

const PaneGeometry& geometry() {
  static const PaneGeometry g(200, 100, testing::glass(0.04, 0.02), CameraSpec{});
  return g;
}

TEST(DropOptics, ModeNamesAndTheMessageForAnUnknownOne) {
  EXPECT_EQ(parse_comp_mode("distort"), CompMode::Distort);
  EXPECT_EQ(parse_comp_mode("raytrace"), CompMode::Raytrace);
  EXPECT_EQ(test::error_text<ValueError>([] { parse_comp_mode("bend"); }),
            "--mode 'bend' is not one of: distort, refract, raytrace");
}

TEST(DropOptics, CameraRayMeetsTheNearFaceUnderThePixelAndProjectsBack) {
  const CameraRay r = camera_ray(geometry(), 30.5, 70.5);
  const Vec2 pane = geometry().pixel_to_pane(30.5, 70.5);
  EXPECT_NEAR(r.on_near_face.z, 0.0, 1e-15);
  EXPECT_NEAR(r.on_near_face.x, pane.x, 1e-12);
  EXPECT_NEAR(r.on_near_face.y, pane.y, 1e-12);
  EXPECT_NEAR(r.direction.length(), 1.0, 1e-12);
  const Vec2 back = scene_hit_px(geometry(), r.camera, r.direction, -10.0);
  EXPECT_NEAR(back.x, 30.5, 1e-9);
  EXPECT_NEAR(back.y, 70.5, 1e-9);
}

TEST(DropOptics, HighlightIsFresnelTimesCosToTheShininess) {
  const Vec3 light(0, 0, 1);
  EXPECT_FLOAT_EQ(specular_highlight(light, light, 400, 0.5), 0.5f);
  const double c = 0.999;
  const Vec3 r(std::sqrt(1 - c * c), 0, c);
  EXPECT_NEAR(specular_highlight(r, light, 400, 0.5), 0.5 * std::pow(c, 400), 1e-6);
  EXPECT_EQ(specular_highlight(Vec3(0, 0, -1), light, 400, 1.0), 0.0f);  // facing away
}

TEST(DropOptics, LeavingWaterFollowsSnellAndTotalReflectionKeepsTheRay) {
  const double s_water = 0.5;  // sin of the angle in water
  const Vec3 in(s_water, 0, std::sqrt(1 - s_water * s_water));
  const Vec3 out = leave_towards_camera(in);
  EXPECT_NEAR(out.x, 1.333 * s_water, 1e-9);  // sin in air = n_water · sin in water
  EXPECT_GT(out.z, 0);
  const Vec3 steep(0.8, 0, 0.6);  // 0.8 > 1/1.333
  const Vec3 kept = leave_towards_camera(steep);
  EXPECT_EQ(kept.x, steep.x);
  EXPECT_EQ(kept.z, steep.z);
}

TEST(DropOptics, TheFactoryMakesTheAnalyticModesAndRefusesRaytrace) {
  const WaterField water(200, 100, 0.04, 0.02);
  const OpticsContext context{geometry(), water, {}};
  EXPECT_NE(make_drop_optics(CompMode::Refract, context), nullptr);
  EXPECT_NE(make_drop_optics(CompMode::Distort, context), nullptr);
  EXPECT_EQ(test::error_text<ValueError>([&] { make_drop_optics(CompMode::Raytrace, context); }),
            "--mode raytrace needs the droplets level set of the sim (--vdb)");
}

}  // namespace
}  // namespace rivulet::comp
