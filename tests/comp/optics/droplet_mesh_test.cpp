// The droplet mesh: a cap's level set meshed without its base on the glass, so a ray from the
// glass up through the cap meets the dome at the cap height h = a·tan(θ/2) (DESIGN.md
// "Simulation model"), with the dome's normal there; the z range is the glass face to the apex.
#include "rivulet/comp/optics/droplet_mesh.h"

#include <cmath>

#include <gtest/gtest.h>

#include "comp/comp_fixtures.h"

namespace rivulet::comp {
namespace {

constexpr double kVoxel = 0.05e-3;
constexpr double kBase = 1.0e-3;  // base radius a
constexpr double kTheta = 90.0;   // a hemisphere: h = a, the dome's normal is radial

TEST(DropletMesh, ARayFromTheGlassMeetsTheDomeNotTheBase) {
  const auto grid = testing::cap_level_set(0, 0, 0.0, kBase, kTheta, +1.0, kVoxel);
  const DropletMesh mesh(*grid, 0.0);
  ASSERT_GT(mesh.triangle_count(), 100u);
  const double h = kBase * std::tan(kTheta * M_PI / 360.0);
  // From just above the glass inside the cap, straight up (+z, towards the camera).
  const auto hit = mesh.intersect(Vec3(0, 0, 1e-6), Vec3(0, 0, 1), 0, 1);
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->distance, h - 1e-6, kVoxel);
  EXPECT_NEAR(hit->normal.z, 1.0, 0.01);
  // From below the glass the first surface is still the dome: the base is not meshed.
  const auto below = mesh.intersect(Vec3(0.3e-3, 0, -1e-3), Vec3(0, 0, 1), 0, 1);
  ASSERT_TRUE(below);
  const double dome_z = std::sqrt(kBase * kBase - 0.3e-3 * 0.3e-3);
  EXPECT_NEAR(below->distance, 1e-3 + dome_z, kVoxel);
}

TEST(DropletMesh, SideNormalsAreRadialAndTheZRangeIsGlassToApex) {
  const auto grid = testing::cap_level_set(0, 0, 0.0, kBase, kTheta, +1.0, kVoxel);
  const DropletMesh mesh(*grid, 0.0);
  // A horizontal ray at half the height meets the hemisphere at x = -sqrt(a^2 - (a/2)^2).
  const double z = 0.5 * kBase, x = std::sqrt(kBase * kBase - z * z);
  const auto hit = mesh.intersect(Vec3(-2e-3, 0, z), Vec3(1, 0, 0), 0, 1);
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->distance, 2e-3 - x, kVoxel);
  EXPECT_NEAR(hit->normal.x, -x / kBase, 0.02);
  EXPECT_NEAR(hit->normal.z, z / kBase, 0.02);
  EXPECT_NEAR(mesh.highest_z(), kBase, kVoxel);
  EXPECT_NEAR(mesh.lowest_z(), 0.0, 2 * kVoxel);
}

TEST(DropletMesh, AnEmptyGridMeshesToNothing) {
  const auto grid = testing::level_set_grid(kVoxel);
  const DropletMesh mesh(*grid, 0.0);
  EXPECT_EQ(mesh.triangle_count(), 0u);
  EXPECT_FALSE(mesh.intersect(Vec3(0, 0, 1), Vec3(0, 0, -1), 0, 10));
  EXPECT_TRUE(std::isinf(mesh.lowest_z()));
}

}  // namespace
}  // namespace rivulet::comp
