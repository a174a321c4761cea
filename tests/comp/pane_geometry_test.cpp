// Pane placement: distance from focal/filmback, projection round trips, aspect errors, CoC.
#include "rivulet/comp/pane_geometry.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "rivulet/core/error.h"

namespace rivulet::comp {
namespace {

GlassSpec pane(double w, double h) {
  GlassSpec g;
  g.pane_width_m = w;
  g.pane_height_m = h;
  return g;
}

TEST(PaneGeometry, DistanceFromFocalAndFilmback) {
  const PaneGeometry g(2048, 1556, pane(0.4, 0.4 * 1556 / 2048), CameraSpec{});
  EXPECT_NEAR(g.pane_distance_m(), 0.4 * 35.0 / 36.0, 1e-12);
}

TEST(PaneGeometry, PaneCornersAtFrameCorners) {
  const PaneGeometry g(200, 100, pane(0.4, 0.2), CameraSpec{});
  EXPECT_NEAR(g.pixel_to_pane(0, 0).x, 0.0, 1e-12);
  EXPECT_NEAR(g.pixel_to_pane(0, 0).y, 0.2, 1e-12);
  EXPECT_NEAR(g.pixel_to_pane(200, 100).x, 0.4, 1e-12);
  EXPECT_NEAR(g.pixel_to_pane(200, 100).y, 0.0, 1e-12);
}

TEST(PaneGeometry, ProjectInvertsRayDirection) {
  const PaneGeometry g(200, 100, pane(0.4, 0.2), CameraSpec{50, 36, std::nullopt, std::nullopt});
  const Vec3 d = g.ray_direction(37.5, 81.25);
  const Vec3 p = g.camera_position() + d * 7.0;
  const Vec2 q = g.project(p);
  EXPECT_NEAR(q.x, 37.5, 1e-9);
  EXPECT_NEAR(q.y, 81.25, 1e-9);
  // The centre ray looks straight down -z.
  const Vec3 c = g.ray_direction(100, 50);
  EXPECT_NEAR(c.z, -1.0, 1e-12);
}

TEST(PaneGeometry, FieldOfViewFromFocalLength) {
  const PaneGeometry g(200, 100, pane(0.4, 0.2), CameraSpec{35, 36, std::nullopt, std::nullopt});
  const Vec3 edge = g.ray_direction(200, 50);
  EXPECT_NEAR(edge.x / -edge.z, 18.0 / 35.0, 1e-12);  // half filmback over focal
}

TEST(PaneGeometry, AspectMismatchIsAnErrorUnlessFitted) {
  EXPECT_THAT([] { PaneGeometry(200, 100, pane(0.4, 0.3), CameraSpec{}); },
              testing::ThrowsMessage<ValueError>(testing::HasSubstr("--fit")));
  EXPECT_NO_THROW(PaneGeometry(200, 100, pane(0.4, 0.201), CameraSpec{}));  // 0.5 %
  const PaneGeometry w(200, 100, pane(0.4, 0.3), CameraSpec{}, FitMode::Width);
  EXPECT_NEAR(w.pixel_to_pane(0, 0).y, 0.15 + 0.1, 1e-12);  // centred vertically, 2 mm/px
  const PaneGeometry h(200, 100, pane(0.4, 0.3), CameraSpec{}, FitMode::Height);
  EXPECT_NEAR(h.pixel_to_pane(0, 0).x, 0.2 - 0.3, 1e-12);  // 3 mm/px, centred horizontally
}

TEST(PaneGeometry, CircleOfConfusionThinLens) {
  CameraSpec cam{35, 36, 2.8, std::nullopt};
  const PaneGeometry g(2048, 1024, pane(0.4, 0.2), cam);
  // c = (f/N) |d - s| / d * f / (s - f), on a 36 mm back of 2048 px.
  const double f = 0.035, a = f / 2.8, d = 0.5, s = 10.0;
  const double expect = a * (s - d) / d * f / (s - f) / 0.036 * 2048;
  EXPECT_NEAR(g.coc_px(d, s), expect, 1e-9);
  EXPECT_NEAR(g.coc_px(s, s), 0.0, 1e-12);
  EXPECT_EQ(PaneGeometry(2048, 1024, pane(0.4, 0.2), CameraSpec{}).coc_px(d, s), 0.0);
}

TEST(PaneGeometry, ParsesNames) {
  EXPECT_EQ(parse_fit_mode("stretch"), FitMode::Stretch);
  EXPECT_THROW(parse_fit_mode("crop"), ValueError);
}

}  // namespace
}  // namespace rivulet::comp
