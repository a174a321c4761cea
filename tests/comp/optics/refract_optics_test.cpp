// Analytic refraction: dry glass is the identity, a hemispherical drop inverts, rims are dark,
// near- and far-side drops both deviate rays, the hand-worked deviation at one point.
#include "rivulet/comp/optics/refract_optics.h"

#include <cmath>

#include <gtest/gtest.h>

#include "comp/comp_fixtures.h"

namespace rivulet::comp {
namespace {

using testing::add_cap;
using testing::glass;

struct Scene {
  WaterField water{200, 100, 0.04, 0.02};
  PaneGeometry geometry{200, 100, glass(0.04, 0.02), CameraSpec{}};
};

TEST(RefractOptics, DryGlassSeesItsOwnPixel) {
  Scene s;
  const RefractOptics optics(OpticsContext{s.geometry, s.water, {}});
  const DropSample d = optics.trace(37.5, 81.5);
  EXPECT_FALSE(d.wet);
  EXPECT_EQ(d.sample_px.x, 37.5);
  EXPECT_EQ(d.sample_px.y, 81.5);
  EXPECT_EQ(d.transmittance, 1.0f);
}

TEST(RefractOptics, HemisphereInvertsAndMinifies) {
  Scene s;
  add_cap(s.water, 0.02, 0.01, 0.004, 90, sim::DropsSide::Far);  // 20 px radius at the centre
  const RefractOptics optics(OpticsContext{s.geometry, s.water, {}});
  const DropSample left = optics.trace(95.5, 50.5), right = optics.trace(104.5, 50.5);
  ASSERT_TRUE(left.wet && right.wet);
  // The right half of the drop sees the scene on the left, and more of it than the 9 px apart
  // (this small pane is only 3.9 cm from the camera, so the effect is mild).
  EXPECT_LT(right.sample_px.x, left.sample_px.x);
  EXPECT_GT(left.sample_px.x - right.sample_px.x, 9.0 * 2);
  const DropSample up = optics.trace(100.5, 45.5), down = optics.trace(100.5, 55.5);
  EXPECT_GT(up.sample_px.y, down.sample_px.y);  // upside down too
}

TEST(RefractOptics, DeviationMatchesSnellAtOnePoint) {
  // Camera ray through the frame centre is along -z; at offset r from the top of a far-side
  // hemisphere of radius R the exit surface is tilted by asin(r / R) and the ray leaves at
  // asin(1.333 r / R): deviation delta. It lands delta * (10 m - ...) off on the scene plane.
  Scene s;
  const double radius = 0.004, r = 0.001;
  add_cap(s.water, 0.02 - r, 0.01, radius, 90, sim::DropsSide::Far);
  const RefractOptics optics(OpticsContext{s.geometry, s.water, {}});
  const DropSample d = optics.trace(100.0, 50.0);
  ASSERT_TRUE(d.wet);
  const double ti = std::asin(r / radius), tt = std::asin(kIorWater * r / radius);
  const double delta = tt - ti;
  // Land point: ray leaves near z = -t - h, travels to z = D - 10; its angle from -z is delta.
  const double h = std::sqrt(radius * radius - r * r);
  const double travel = 10.0 - s.geometry.pane_distance_m() - 0.005 - h;
  const double offset_m = std::tan(delta) * travel;  // towards the drop's axis, i.e. -x
  // Project back: the dry ray hits x = 0.02 at the same plane; the image offset is the angle
  // seen from the camera, offset / 10 m, in pixels of D tan / (0.04 m / 200 px).
  const double expect_px = -offset_m / 10.0 * s.geometry.pane_distance_m() / (0.04 / 200);
  EXPECT_NEAR(d.sample_px.x - 100.0, expect_px, std::abs(expect_px) * 0.01);
}

TEST(RefractOptics, SteepRimIsTotallyReflected) {
  Scene s;
  add_cap(s.water, 0.02, 0.01, 0.004, 90, sim::DropsSide::Far);
  const RefractOptics optics(OpticsContext{s.geometry, s.water, {}});
  // 17.5 px from the centre, plus 1.5 px of shift through the glass: the surface is tilted
  // asin(0.95) = 72 deg > critical 48.6 deg.
  const DropSample d = optics.trace(117.5, 50.5);
  ASSERT_TRUE(d.wet);
  EXPECT_EQ(d.transmittance, 0.0f);
  EXPECT_EQ(d.reflectance, 1.0f);
  const DropSample centre = optics.trace(100.5, 50.5);
  EXPECT_GT(centre.transmittance, 0.9f);
  EXPECT_LT(centre.reflectance, 0.05f);
}

TEST(RefractOptics, NearSideDropAlsoInverts) {
  WaterField water(200, 100, 0.04, 0.02);
  const PaneGeometry g(200, 100, glass(0.04, 0.02, sim::DropsSide::Near), CameraSpec{});
  add_cap(water, 0.02, 0.01, 0.004, 60, sim::DropsSide::Near);
  const RefractOptics optics(OpticsContext{g, water, {}});
  const DropSample left = optics.trace(95.5, 50.5), right = optics.trace(104.5, 50.5);
  ASSERT_TRUE(left.wet && right.wet);
  EXPECT_LT(right.sample_px.x, left.sample_px.x);
}

}  // namespace
}  // namespace rivulet::comp
