// The drops as OpenVDB points: one point per drop with volume, at its contact disc's centre on
// the face the drops sit on, with v, volume and id read back through AttributeHandle.
#include "rivulet/io/vdb_points.h"

#include <openvdb/points/PointCount.h>

#include <map>

#include <gtest/gtest.h>

namespace rivulet::io {
namespace {

TEST(DropPoints, OnePointPerDropWithItsAttributes) {
  std::vector<sim::Droplet> drops(3);
  for (int k = 0; k < 3; ++k) {
    drops[k].id = 100 + k;
    drops[k].x_m = 0.01 * (k + 1);
    drops[k].y_m = 0.02;
    drops[k].vx_m_s = 0.001 * k;
    drops[k].vy_m_s = -0.002;
    drops[k].volume_m3 = (k + 1) * 1e-9;
    drops[k].contact_angle_rad = 1.0;
  }
  drops.push_back(drops[0]);
  drops.back().volume_m3 = 0;  // evaporated: no point
  const auto grid = build_drop_points(drops, sim::DropsSide::Far, 4e-3);
  EXPECT_EQ(grid->getName(), "drops");
  ASSERT_EQ(openvdb::points::pointCount(grid->tree()), 3u);

  std::map<std::int64_t, std::pair<openvdb::Vec3d, std::pair<openvdb::Vec3f, float>>> seen;
  for (auto leaf = grid->tree().cbeginLeaf(); leaf; ++leaf) {
    const auto& set = leaf->attributeSet();
    openvdb::points::AttributeHandle<openvdb::Vec3f> p(*set.getConst("P"));
    openvdb::points::AttributeHandle<openvdb::Vec3f> v(*set.getConst("v"));
    openvdb::points::AttributeHandle<float> volume(*set.getConst("volume"));
    openvdb::points::AttributeHandle<std::int64_t> id(*set.getConst("id"));
    for (auto it = leaf->beginIndexOn(); it; ++it) {
      const openvdb::Vec3d world =
          grid->transform().indexToWorld(it.getCoord().asVec3d() + p.get(*it));
      seen[id.get(*it)] = {world, {v.get(*it), volume.get(*it)}};
    }
  }
  ASSERT_EQ(seen.size(), 3u);
  for (int k = 0; k < 3; ++k) {
    const auto& [world, rest] = seen.at(100 + k);
    EXPECT_NEAR(world.x(), 0.01 * (k + 1), 1e-7);
    EXPECT_NEAR(world.y(), 0.02, 1e-7);
    EXPECT_NEAR(world.z(), -4e-3, 1e-7);  // far face
    EXPECT_FLOAT_EQ(rest.first.x(), 0.001f * k);
    EXPECT_FLOAT_EQ(rest.first.y(), -0.002f);
    EXPECT_FLOAT_EQ(rest.second, static_cast<float>((k + 1) * 1e-9));
  }
}

TEST(DropPoints, NearFacePointsSitOnZZero) {
  std::vector<sim::Droplet> drops(1);
  drops[0].x_m = 0.5;
  drops[0].y_m = 0.25;
  drops[0].volume_m3 = 1e-9;
  const auto grid = build_drop_points(drops, sim::DropsSide::Near, 4e-3);
  const auto leaf = grid->tree().cbeginLeaf();
  ASSERT_TRUE(leaf);
  openvdb::points::AttributeHandle<openvdb::Vec3f> p(*leaf->attributeSet().getConst("P"));
  const auto it = leaf->beginIndexOn();
  const openvdb::Vec3d world = grid->transform().indexToWorld(it.getCoord().asVec3d() + p.get(*it));
  EXPECT_NEAR(world.z(), 0.0, 1e-7);
  EXPECT_NEAR(world.x(), 0.5, 1e-7);
}

}  // namespace
}  // namespace rivulet::io
