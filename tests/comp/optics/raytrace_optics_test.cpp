// Ray tracing through a level-set cap built in code: agreement with the analytic refraction on a
// flat cap, clean glass where the mesh has no water, and total internal reflection at the rim.
#include "rivulet/comp/optics/raytrace_optics.h"

#include <cmath>
#include <cstdio>
#include <string>

#include <gtest/gtest.h>

#include "comp/comp_fixtures.h"

namespace rivulet::comp {
namespace {

using testing::add_cap;
using testing::cap_level_set;
using testing::glass;

struct Scene {
  WaterField water{400, 200, 0.04, 0.02};
  PaneGeometry geometry{400, 200, glass(0.04, 0.02), CameraSpec{}};
};

TEST(RaytraceOptics, AgreesWithRefractOnAFlatCap) {
  Scene s;
  const double a = 0.003, theta = 25, t = s.geometry.glass().thickness_m;
  add_cap(s.water, 0.02, 0.01, a, theta, sim::DropsSide::Far);
  auto grid = cap_level_set(0.02, 0.01, -t, a, theta, -1.0, 0.5e-4);
  auto mesh = std::make_shared<DropletMesh>(*grid, -t);
  ASSERT_GT(mesh->triangle_count(), 100u);
  const OpticsContext context{s.geometry, s.water, {}};
  const RaytraceOptics ray(context, mesh);
  const RefractOptics ana(context);
  double diff = 0, size = 0;
  int n = 0;
  for (int y = 180 / 2 - 20; y <= 100 + 20; y += 4) {
    for (int x = 200 - 20; x <= 200 + 20; x += 4) {
      const DropSample r = ray.trace(x + 0.5, y + 0.5), q = ana.trace(x + 0.5, y + 0.5);
      if (!q.wet || !r.wet) continue;
      const Vec2 dr = r.sample_px - Vec2(x + 0.5, y + 0.5),
                 dq = q.sample_px - Vec2(x + 0.5, y + 0.5);
      diff += (dr - dq).length();
      size += dq.length();
      EXPECT_NEAR(r.transmittance, q.transmittance, 0.02);
      ++n;
    }
  }
  ASSERT_GT(n, 50);
  // Stated tolerance: the mean offset differs by less than 5 % of the mean offset.
  EXPECT_LT(diff / size, 0.05) << "mean offset " << size / n << " px";
  RecordProperty("relative_offset_difference", std::to_string(diff / size));
  std::printf("refract vs raytrace: %.4f of a %.1f px mean offset over %d pixels\n", diff / size,
              size / n, n);
  EXPECT_GT(size / n, 5.0);
}

TEST(RaytraceOptics, CleanGlassWhereTheMeshHasNoWater) {
  Scene s;
  const double t = s.geometry.glass().thickness_m;
  auto grid = cap_level_set(0.02, 0.01, -t, 0.002, 60, -1.0, 0.5e-4);
  const RaytraceOptics ray(OpticsContext{s.geometry, s.water, {}},
                           std::make_shared<DropletMesh>(*grid, -t));
  const DropSample d = ray.trace(20.5, 20.5);
  EXPECT_FALSE(d.wet);
  EXPECT_EQ(d.sample_px.x, 20.5);
}

TEST(RaytraceOptics, HemisphereRimIsTotallyReflected) {
  Scene s;
  const double a = 0.003, t = s.geometry.glass().thickness_m;
  add_cap(s.water, 0.02, 0.01, a, 90, sim::DropsSide::Far);
  auto grid = cap_level_set(0.02, 0.01, -t, a, 89.9, -1.0, 0.5e-4);
  const RaytraceOptics ray(OpticsContext{s.geometry, s.water, {}},
                           std::make_shared<DropletMesh>(*grid, -t));
  const DropSample rim = ray.trace(200 + 24.5, 100.5);  // ~0.9 a after the glass shift
  ASSERT_TRUE(rim.wet);
  EXPECT_LT(rim.transmittance, 0.05f);
  const DropSample centre = ray.trace(200.5, 100.5);
  EXPECT_GT(centre.transmittance, 0.9f);
  // Inverted like the analytic hemisphere.
  EXPECT_LT(ray.trace(205.5, 100.5).sample_px.x, ray.trace(195.5, 100.5).sample_px.x);
}

}  // namespace
}  // namespace rivulet::comp
