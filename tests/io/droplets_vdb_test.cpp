// The droplets level set for `--mode raytrace`: a float level set is read with its values, and
// a grid of another type or class is refused with a message naming the file and what it is.
#include "rivulet/io/droplets_vdb.h"

#include <string>

#include <gtest/gtest.h>
#include <openvdb/io/File.h>
#include <openvdb/tools/LevelSetSphere.h>

#include "error_text.h"
#include "rivulet/core/error.h"
#include "temp_dir_fixture.h"

namespace rivulet::io {
namespace {

class DropletsVdbTest : public TempDirTest {
 protected:
  std::string write(const std::string& file, openvdb::GridBase::Ptr grid) const {
    const std::string p = (dir / file).string();
    grid->setName("droplets");
    openvdb::io::File(p).write({grid});
    return p;
  }
  static std::string error_of(const std::string& path) {
    return test::error_text<IoError>([&] { read_droplets_grid(path); });
  }
};

TEST_F(DropletsVdbTest, ReadsTheLevelSetWithItsValues) {
  openvdb::initialize();
  auto sphere = openvdb::tools::createLevelSetSphere<openvdb::FloatGrid>(0.5f, {0, 0, 0}, 0.05f);
  const std::string p = write("sphere.vdb", sphere);
  const openvdb::FloatGrid::Ptr grid = read_droplets_grid(p);
  ASSERT_TRUE(grid);
  EXPECT_EQ(grid->getGridClass(), openvdb::GRID_LEVEL_SET);
  EXPECT_NEAR(grid->voxelSize()[0], 0.05, 1e-9);  // stored as a float
  // On the surface 0, one voxel (0.05) inside -0.05: the sphere's signed distance.
  const auto acc = grid->getConstAccessor();
  EXPECT_NEAR(acc.getValue(openvdb::Coord(10, 0, 0)), 0.0f, 1e-4);
  EXPECT_NEAR(acc.getValue(openvdb::Coord(9, 0, 0)), -0.05f, 1e-4);
}

TEST_F(DropletsVdbTest, AGridOfAnotherTypeIsNamed) {
  openvdb::initialize();
  const std::string p = write("vec.vdb", openvdb::Vec3SGrid::create());
  EXPECT_EQ(error_of(p), "VDB '" + p + "': grid 'droplets' is a vec3s, expected a float level set");
}

TEST_F(DropletsVdbTest, AFogVolumeIsNotALevelSet) {
  openvdb::initialize();
  auto fog = openvdb::FloatGrid::create(0.0f);
  fog->setGridClass(openvdb::GRID_FOG_VOLUME);
  fog->tree().setValue(openvdb::Coord(1, 2, 3), 1.0f);
  const std::string p = write("fog.vdb", fog);
  EXPECT_EQ(error_of(p), "VDB '" + p + "': grid 'droplets' is not a level set (class fog volume)");
}

}  // namespace
}  // namespace rivulet::io
