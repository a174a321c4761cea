// The tree check before OpenVDB reads a grid (io/vdb_tree_check.h, through io/vdb_reader.h and
// `info`): every standard grid type, compressed each way OpenVDB writes, passes it and reads as
// openvdb::io::File reads it; a block whose byte count or Blosc header disagrees with its node,
// metadata that ends early or has a fixed-size value of the wrong size, and the damaged files
// the fuzz target found (reads past a buffer inside OpenVDB, gigabytes allocated) are refused
// with a message naming the file.
#include "rivulet/io/vdb_tree_check.h"

#include <openvdb/io/Compression.h>
#include <openvdb/openvdb.h>
#include <openvdb/points/PointConversion.h>
#include <openvdb/tools/LevelSetSphere.h>

#include <cstring>
#include <filesystem>
#include <fstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "rivulet/core/error.h"
#include "rivulet/io/vdb_info.h"
#include "rivulet/io/vdb_reader.h"
#include "temp_dir_fixture.h"

namespace rivulet::io {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

std::string file_bytes(const std::string& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

class VdbTreeCheckTest : public TempDirTest {
 protected:
  void SetUp() override {
    TempDirTest::SetUp();
    openvdb::initialize();
  }
  std::string write(const std::string& file, const openvdb::GridBase::Ptr& grid,
                    std::uint32_t compression) const {
    const std::string p = (dir / file).string();
    openvdb::io::File f(p);
    f.setCompression(compression);
    f.write({grid});
    return p;
  }
  std::string write_bytes(const std::string& file, const std::string& bytes) const {
    const std::string p = (dir / file).string();
    std::ofstream(p, std::ios::binary) << bytes;
    return p;
  }
  // The message `info` gives `p` (a test failure when it reads it).
  static std::string info_error(const std::string& p) {
    try {
      vdb_file_info(p);
      ADD_FAILURE() << p << " was read";
    } catch (const IoError& e) {
      return e.what();
    }
    return "";
  }
  static std::string read_error(const std::string& p, const std::string& grid) {
    try {
      read_vdb_grid(p, grid);
      ADD_FAILURE() << grid << " of " << p << " was read";
    } catch (const IoError& e) {
      return e.what();
    }
    return "";
  }
  // A float grid with one active voxel of `value`: its one leaf's data block holds 4 bytes.
  static openvdb::FloatGrid::Ptr one_voxel(float value) {
    auto g = openvdb::FloatGrid::create(0.5f);
    g->setName("one");
    g->tree().setValueOn(openvdb::Coord(1, 2, 3), value);
    return g;
  }
};

template <class GridT>
typename GridT::Ptr filled(const char* name, const typename GridT::ValueType& value) {
  auto g = GridT::create();
  g->setName(name);
  g->tree().fill(openvdb::CoordBBox(openvdb::Coord(-5, 0, 0), openvdb::Coord(20, 9, 3)), value);
  g->tree().setValueOn(openvdb::Coord(300, -40, 7), value);  // a second root child
  g->tree().voxelizeActiveTiles();
  return g;
}

TEST_F(VdbTreeCheckTest, EveryStandardGridTypeInEveryCompressionIsReadAsOpenVdbReadsIt) {
  using namespace openvdb;
  auto sphere = tools::createLevelSetSphere<FloatGrid>(0.5f, Vec3f(0.1f, -0.2f, 0.3f), 0.02f);
  sphere->setName("sphere");
  auto half = sphere->deepCopy();
  half->setName("half");
  half->setSaveFloatAsHalf(true);
  auto half_vectors = filled<Vec3SGrid>("half_vectors", Vec3s(0.25f, -1.5f, 2.0f));
  half_vectors->setSaveFloatAsHalf(true);
  std::vector<Vec3R> positions{{0.1, 0.2, 0.3}, {1.5, -2.0, 0.25}, {4.0, 4.0, 4.0}};
  auto points = points::createPointDataGrid<points::NullCodec, points::PointDataGrid>(
      positions, *math::Transform::createLinearTransform(0.5));
  points->setName("points");
  const GridBase::Ptr grids[] = {sphere,
                                 half,
                                 filled<DoubleGrid>("double", 2.5),
                                 filled<Int32Grid>("int32", 7),
                                 filled<Int64Grid>("int64", -9),
                                 filled<Vec3SGrid>("vec3s", Vec3s(1, 2, 3)),
                                 half_vectors,
                                 filled<Vec3DGrid>("vec3d", Vec3d(1, 2, 3)),
                                 filled<Vec3IGrid>("vec3i", Vec3i(1, 2, 3)),
                                 filled<BoolGrid>("bool", true),
                                 filled<MaskGrid>("mask", true),
                                 points};
  const std::uint32_t compressions[] = {
      openvdb::io::COMPRESS_NONE, openvdb::io::COMPRESS_ACTIVE_MASK,
      openvdb::io::COMPRESS_ZIP | openvdb::io::COMPRESS_ACTIVE_MASK,
      openvdb::io::COMPRESS_BLOSC | openvdb::io::COMPRESS_ACTIVE_MASK, openvdb::io::COMPRESS_BLOSC};
  for (const auto& grid : grids) {
    for (const std::uint32_t c : compressions) {
      SCOPED_TRACE(grid->getName() + " " + openvdb::io::compressionToString(c));
      const std::string p = write(grid->getName() + std::to_string(c) + ".vdb", grid, c);
      EXPECT_NO_THROW(check_vdb_file(p));
      const nlohmann::json info = vdb_file_info(p);
      ASSERT_EQ(info["grids"].size(), 1u);
      EXPECT_EQ(info["grids"][0]["activeVoxels"].get<Index64>(), grid->activeVoxelCount());
      const GridBase::Ptr ours = read_vdb_grid(p, grid->getName());
      EXPECT_EQ(ours->activeVoxelCount(), grid->activeVoxelCount());
      EXPECT_EQ(ours->evalActiveVoxelBoundingBox(), grid->evalActiveVoxelBoundingBox());
    }
  }
}

TEST_F(VdbTreeCheckTest, AnUncompressedBlockLongerThanItsNodeIsRefused) {
  // Blosc stores the leaf's 4 bytes after a 16-byte header of its own, flagged as copied, and
  // OpenVDB puts the 20-byte size before it. A size of -400 says "400 bytes, uncompressed":
  // OpenVDB 10.0 would read them into the leaf's 4-byte buffer before comparing.
  const float value = 1234.5f;
  std::string bytes =
      file_bytes(write("one.vdb", one_voxel(value),
                       openvdb::io::COMPRESS_BLOSC | openvdb::io::COMPRESS_ACTIVE_MASK));
  const std::size_t at = bytes.rfind(std::string(reinterpret_cast<const char*>(&value), 4));
  ASSERT_NE(at, std::string::npos);
  std::int64_t stored = 0;
  std::memcpy(&stored, bytes.data() + at - 24, 8);
  ASSERT_EQ(stored, 20);  // the block's size, as worked out above
  stored = -400;
  std::memcpy(bytes.data() + at - 24, &stored, 8);
  const std::string p = write_bytes("long-block.vdb", bytes);
  const std::string expected = "VDB '" + p +
                               "' is damaged: grid 'one' has an uncompressed block of byte count "
                               "-400 where its node holds 4";
  EXPECT_THAT(read_error(p, "one"), HasSubstr(expected));
  EXPECT_THAT(info_error(p), HasSubstr(expected));
}

TEST_F(VdbTreeCheckTest, ABloscHeaderThatDisagreesWithItsBlockIsRefused) {
  const float value = -7.25f;
  std::string bytes =
      file_bytes(write("one.vdb", one_voxel(value),
                       openvdb::io::COMPRESS_BLOSC | openvdb::io::COMPRESS_ACTIVE_MASK));
  const std::size_t at = bytes.rfind(std::string(reinterpret_cast<const char*>(&value), 4));
  ASSERT_NE(at, std::string::npos);
  const std::uint32_t uncompressed = 4000;  // Blosc's header: its output size, at byte 4
  std::memcpy(bytes.data() + at - 16 + 4, &uncompressed, 4);
  const std::string p = write_bytes("blosc-header.vdb", bytes);
  EXPECT_THAT(info_error(p), HasSubstr("VDB '" + p +
                                       "' is damaged: grid 'one' has a Blosc block whose "
                                       "header does not match its 20 bytes for 4"));
}

TEST_F(VdbTreeCheckTest, MetadataThatEndsEarlyOrHasAValueOfTheWrongSizeIsRefused) {
  const std::string p = (dir / "meta.vdb").string();
  openvdb::MetaMap meta;
  meta.insertMeta("gain", openvdb::FloatMetadata(2.0f));
  openvdb::io::File(p).write({one_voxel(1.0f)}, meta);
  const std::string bytes = file_bytes(p);
  // The file's metadata: a count (1), then "gain", "float" and the value's 4 bytes.
  const std::string entry("\x01\0\0\0\x04\0\0\0gain\x05\0\0\0float\x04\0\0\0", 25);
  const std::size_t at = bytes.find(entry);
  ASSERT_NE(at, std::string::npos);

  std::string many = bytes;
  const std::uint32_t count = 0xfffffff0u;  // OpenVDB would read on past the end
  std::memcpy(many.data() + at, &count, 4);
  const std::string many_p = write_bytes("many.vdb", many);
  EXPECT_THAT(info_error(many_p),
              HasSubstr("VDB '" + many_p + "' is damaged: metadata entry 1 of 4294967280"));

  std::string wide = bytes;
  const std::uint32_t value_bytes = 100;  // OpenVDB reads 4 whatever this says
  std::memcpy(wide.data() + at + entry.size() - 4, &value_bytes, 4);
  const std::string wide_p = write_bytes("wide.vdb", wide);
  EXPECT_THAT(read_error(wide_p, "one"),
              HasSubstr("VDB '" + wide_p +
                        "' is damaged: metadata entry 0 of type float has a value of 100 bytes "
                        "where the type holds 4"));
}

TEST_F(VdbTreeCheckTest, TheDamagedFilesTheFuzzTargetFoundAreRefused) {
  // Each read past a buffer inside OpenVDB 10.0 (overrun-*) or had it allocate gigabytes
  // (memory-*) before these checks; a damaged point grid's buffers (points-*) stopped it on an
  // assertion or took 11 GB, and are now read in a child process (io/isolated_read.h).
  const fs::path seeds = fs::path(RIVULET_SOURCE_DIR) / "tests" / "fuzz" / "seeds" / "vdb_header";
  int files = 0;
  for (const auto& entry : fs::directory_iterator(seeds)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind("overrun-", 0) != 0 && name.rfind("memory-", 0) != 0 &&
        name.rfind("points-", 0) != 0) {
      continue;
    }
    SCOPED_TRACE(name);
    ++files;
    const std::string p = entry.path().string();
    EXPECT_THAT(info_error(p), HasSubstr("'" + p + "'"));
    // The comp reads one grid: a file whose damage lies in another grid may give it (under the
    // sanitizers a read past a buffer fails the test).
    try {
      read_vdb_grid(p, "droplets");
    } catch (const IoError& e) {
      EXPECT_THAT(e.what(), HasSubstr("'" + p + "'"));
    }
  }
  EXPECT_EQ(files, 17);
}

}  // namespace
}  // namespace rivulet::io
