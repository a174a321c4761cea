// The droplets level set against the spherical-cap formulas (DESIGN.md "Simulation model":
// a = base radius, h = a tan(theta/2), V = pi h (3a^2 + h^2) / 6), on both glass faces, for two
// close drops (one joined shape, counted by OpenVDB's segmentSDF), and its velocity grid.
#include "rivulet/io/vdb_level_set.h"

#include <openvdb/tools/LevelSetUtil.h>

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "sim/droplet_fixtures.h"

#include "rivulet/sim/contact_line.h"

#include "rivulet/core/error.h"

namespace rivulet::io {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kVoxel = 0.25e-3;
constexpr double kGlass = 5e-3;

using rivulet::testing::drop_at;

/// Base radius of a cap of `volume_ul` at `theta_deg`, worked by hand from V(a, theta).
double base_radius_m(double volume_ul, double theta_deg) {
  const double t = std::tan(theta_deg * kPi / 360);
  return std::cbrt(volume_ul * 1e-9 * 6 / (kPi * t * (3 + t * t)));
}

LevelSetOptions options_for(sim::DropsSide face) {
  LevelSetOptions o;
  o.voxel_m = kVoxel;
  o.face = face;
  o.glass_thickness_m = kGlass;
  return o;
}

/// Nearest-voxel signed distance at world (x, y, z), as the users' check samples it.
double sdf(const openvdb::FloatGrid& g, double x, double y, double z) {
  const openvdb::Coord i = g.transform().worldToIndexCellCentered(openvdb::Vec3d(x, y, z));
  return g.getConstAccessor().getValue(i);
}

/// World z at distance zp from the glass face on `face`'s side.
double world_z(sim::DropsSide face, double zp) {
  return face == sim::DropsSide::Near ? zp : -kGlass - zp;
}

/// First height above the centre (steps of voxel/4) where the distance turns >= 0.
double crossing_height(const openvdb::FloatGrid& g, sim::DropsSide face, double x, double y) {
  for (int k = 1; k < 200; ++k) {
    const double zp = k * kVoxel / 4;
    if (sdf(g, x, y, world_z(face, zp)) >= 0) return zp;
  }
  return -1;
}

/// First radius from the centre (steps of voxel/8 along +x) where the distance at height zp turns
/// >= 0.
double crossing_radius(const openvdb::FloatGrid& g, sim::DropsSide face, double x, double y,
                       double zp) {
  for (int k = 0; k < 800; ++k) {
    const double r = k * kVoxel / 8;
    if (sdf(g, x + r, y, world_z(face, zp)) >= 0) return r;
  }
  return -1;
}

class DropletLevelSet : public ::testing::TestWithParam<sim::DropsSide> {};

// A running drop's stretched, cornered footprint (sim/contact_line.h): the level set's surface
// lies within a voxel of the height field the AOVs carry, at every point of a grid over it where
// the surface is less steep than 45 degrees.
TEST_P(DropletLevelSet, AnElongatedDropsSurfaceIsTheHeightFieldsWithinAVoxel) {
  const sim::DropsSide face = GetParam();
  const double x0 = 0.03, y0 = 0.07;
  std::vector<sim::Droplet> drops = {drop_at(x0, y0, 10.0, 60.0)};
  const sim::ShapeAngles glass = sim::shape_angles(70 * kPi / 180, 50 * kPi / 180, kPi / 3);
  drops[0].shape = sim::running_shape(1.6 * glass.corner_ca, 0.6, -0.8, glass);
  const field::HeightField hf(drops, nullptr);
  const DropletGrids grids = build_droplet_grids(hf, options_for(face));
  const openvdb::FloatGrid& g = *grids.droplets;
  const double a = base_radius_m(10.0, 60.0);
  int checked = 0;
  double length_lo = 0, length_hi = 0;  // extent along the axis where there is water
  for (int iu = -60; iu <= 60; ++iu) {
    for (int iv = -40; iv <= 40; ++iv) {
      const double u = iu * a / 20, v = iv * a / 20;
      const double x = x0 + 0.6 * u - 0.8 * v, y = y0 - 0.8 * u - 0.6 * v;
      const double h = hf.cap_height_m(x, y);
      if (h > 0 && iv == 0) {
        length_lo = std::min(length_lo, u);
        length_hi = std::max(length_hi, u);
      }
      const field::WaterSample ws = hf.sample(x, y);
      // where the surface is steeper than 45 degrees a column's crossing also moves with the
      // half-voxel sampling across: those points are the rim's, checked by the round test
      if (h < 2 * kVoxel || ws.cap_dx * ws.cap_dx + ws.cap_dy * ws.cap_dy > 1) continue;
      // a voxel, plus the quarter-voxel step of the probe that finds the crossing
      EXPECT_NEAR(crossing_height(g, face, x, y), h, 1.25 * kVoxel) << u << ", " << v;
      ++checked;
    }
  }
  EXPECT_GT(checked, 200);
  EXPECT_GT((length_hi - length_lo) / (2 * a), 1.2);  // it is longer than the round drop
}

TEST_P(DropletLevelSet, SingleDropHasTheCapsHeightAndFootprint) {
  const sim::DropsSide face = GetParam();
  const double x0 = 0.03, y0 = 0.07;
  const std::vector<sim::Droplet> drops = {drop_at(x0, y0, 10.0, 60.0)};
  const field::HeightField hf(drops, nullptr);
  const DropletGrids grids = build_droplet_grids(hf, options_for(face));
  const openvdb::FloatGrid& g = *grids.droplets;
  EXPECT_EQ(g.getName(), "droplets");
  EXPECT_EQ(g.getGridClass(), openvdb::GRID_LEVEL_SET);
  EXPECT_DOUBLE_EQ(g.voxelSize()[0], kVoxel);
  EXPECT_FLOAT_EQ(g.background(), static_cast<float>(3 * kVoxel));

  const double a = base_radius_m(10.0, 60.0);  // 2.149 mm
  const double h = a * std::tan(kPi / 6);      // 1.241 mm
  EXPECT_NEAR(crossing_height(g, face, x0, y0), h, kVoxel);
  // At the first voxel row (half a voxel off the glass) the cap's radius is that of the sphere
  // R = a / sin(theta) at height zp: sqrt(R^2 - (zp + R - h)^2), within a voxel of a.
  const double zp = kVoxel / 2, R = a / std::sin(kPi / 3);
  const double r_at = std::sqrt(R * R - (zp + R - h) * (zp + R - h));
  const double r = crossing_radius(g, face, x0, y0, zp);
  EXPECT_NEAR(r, r_at, kVoxel);
  EXPECT_NEAR(r, a, kVoxel);
  // Inside is negative, outside positive: in the glass, on the other face, beside the drop.
  EXPECT_LT(sdf(g, x0, y0, world_z(face, 0.2e-3)), 0);
  EXPECT_LT(sdf(g, x0, y0, world_z(face, h / 2)), 0);
  EXPECT_GT(sdf(g, x0, y0, world_z(face, -kGlass / 2)), 0);
  EXPECT_GT(sdf(g, x0, y0, world_z(face, h + 2 * kVoxel)), 0);
  EXPECT_GT(sdf(g, x0 + 2 * a, y0, world_z(face, zp)), 0);
  // The other face of the glass is dry.
  const double other = face == sim::DropsSide::Near ? -kGlass - zp : zp;
  EXPECT_GT(sdf(g, x0, y0, other), 0);
  // Near the apex the distance is a distance: about 1 voxel per voxel of height.
  const double d1 = sdf(g, x0, y0, world_z(face, h + kVoxel));
  EXPECT_NEAR(d1, kVoxel, 0.6 * kVoxel);
}

TEST_P(DropletLevelSet, DropsWhoseRimsAreAFifthOfARadiusApartAreOneShape) {
  const sim::DropsSide face = GetParam();
  const double a = base_radius_m(10.0, 60.0);
  const double x0 = 0.03, y0 = 0.05, gap = 0.2 * a;
  const std::vector<sim::Droplet> close = {drop_at(x0, y0, 10.0, 60.0),
                                           drop_at(x0 + 2 * a + gap, y0, 10.0, 60.0)};
  const field::HeightField hf(close, nullptr);
  const DropletGrids grids = build_droplet_grids(hf, options_for(face));
  // Water between the rims, in the first voxel row off the glass.
  EXPECT_LT(sdf(*grids.droplets, x0 + a + gap / 2, y0, world_z(face, kVoxel / 2)), 0);
  std::vector<openvdb::FloatGrid::Ptr> segments;
  openvdb::tools::segmentSDF(*grids.droplets, segments);
  EXPECT_EQ(segments.size(), 1u);

  // The same drops a radius and a half apart stay two shapes.
  const std::vector<sim::Droplet> apart = {drop_at(x0, y0, 10.0, 60.0),
                                           drop_at(x0 + 3.5 * a, y0, 10.0, 60.0)};
  const field::HeightField hf_apart(apart, nullptr);
  const DropletGrids apart_grids = build_droplet_grids(hf_apart, options_for(face));
  EXPECT_GT(sdf(*apart_grids.droplets, x0 + 1.75 * a, y0, world_z(face, kVoxel / 2)), 0);
  segments.clear();
  openvdb::tools::segmentSDF(*apart_grids.droplets, segments);
  EXPECT_EQ(segments.size(), 2u);
}

INSTANTIATE_TEST_SUITE_P(BothFaces, DropletLevelSet,
                         ::testing::Values(sim::DropsSide::Near, sim::DropsSide::Far),
                         [](const auto& p) {
                           return p.param == sim::DropsSide::Near ? "Near" : "Far";
                         });

TEST(DropletLevelSetWork, DependsOnTheDropsNotOnThePane) {
  // The same drop on a 10 cm and on a 10 m pane: identical voxels (the pane is never scanned).
  const std::vector<sim::Droplet> drops = {drop_at(0.05, 0.05, 10.0, 60.0)};
  sim::Droplet far_corner = drops[0];
  far_corner.volume_m3 = 0;  // a zero-volume drop at the far corner of a big pane: ignored
  far_corner.x_m = far_corner.y_m = 9.9;
  const std::vector<sim::Droplet> big = {drops[0], far_corner};
  const field::HeightField small_field(drops, nullptr), big_field(big, nullptr);
  const auto o = options_for(sim::DropsSide::Near);
  const DropletGrids a = build_droplet_grids(small_field, o);
  const DropletGrids b = build_droplet_grids(big_field, o);
  EXPECT_EQ(a.droplets->activeVoxelCount(), b.droplets->activeVoxelCount());
  EXPECT_EQ(a.droplets->evalActiveVoxelBoundingBox(), b.droplets->evalActiveVoxelBoundingBox());
  // The band holds about the cap's surface area (2 pi R h + pi a^2) times 6 voxels of width.
  const double av = base_radius_m(10.0, 60.0), hv = av * std::tan(kPi / 6);
  const double area = 2 * kPi * (av / std::sin(kPi / 3)) * hv + kPi * av * av;
  const double band_voxels = area * 6 * kVoxel / std::pow(kVoxel, 3);
  EXPECT_GT(static_cast<double>(a.droplets->activeVoxelCount()), 0.5 * band_voxels);
  EXPECT_LT(static_cast<double>(a.droplets->activeVoxelCount()), 1.5 * band_voxels);
}

TEST(DropletLevelSetVelocity, ActiveVoxelsCarryTheirDropsVelocity) {
  std::vector<sim::Droplet> drops = {drop_at(0.02, 0.05, 10.0, 60.0),
                                     drop_at(0.06, 0.05, 10.0, 60.0)};
  drops[0].vx_m_s = 0.01;
  drops[1].vy_m_s = -0.03;
  const field::HeightField hf(drops, nullptr);
  auto o = options_for(sim::DropsSide::Far);
  o.velocity = true;
  const DropletGrids grids = build_droplet_grids(hf, o);
  ASSERT_TRUE(grids.velocity);
  EXPECT_EQ(grids.velocity->getName(), "velocity");
  EXPECT_EQ(grids.velocity->activeVoxelCount(), grids.droplets->activeVoxelCount());
  const auto at = [&](double x) {
    const double zp = 1.2e-3;  // near the apex of each drop (h = 1.24 mm)
    const openvdb::Coord i =
        grids.velocity->transform().worldToIndexCellCentered(openvdb::Vec3d(x, 0.05, -kGlass - zp));
    return grids.velocity->getConstAccessor().getValue(i);
  };
  EXPECT_FLOAT_EQ(at(0.02).x(), 0.01f);
  EXPECT_FLOAT_EQ(at(0.02).y(), 0.0f);
  EXPECT_FLOAT_EQ(at(0.06).x(), 0.0f);
  EXPECT_FLOAT_EQ(at(0.06).y(), -0.03f);
}

TEST(DropletLevelSetOptions, RefusesAVoxelThatIsNotPositive) {
  const std::vector<sim::Droplet> drops = {drop_at(0.05, 0.05, 10.0, 60.0)};
  const field::HeightField hf(drops, nullptr);
  auto o = options_for(sim::DropsSide::Near);
  o.voxel_m = 0;
  EXPECT_THROW(build_droplet_grids(hf, o), ValueError);
}

}  // namespace
}  // namespace rivulet::io
