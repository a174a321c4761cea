// vdb_file_info: a VDB written here with three active voxels at known coordinates and voxel size
// is reported with those counts, bounding boxes and metadata; non-VDB bytes are refused.
#include "rivulet/io/vdb_info.h"

#include <openvdb/openvdb.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include <gtest/gtest.h>

#include "rivulet/core/error.h"

namespace rivulet::io {
namespace {

namespace fs = std::filesystem;

fs::path temp_file(const std::string& name) {
  return fs::temp_directory_path() /
         ("rivulet-vdb-info-" + std::to_string(::getpid()) + "-" + name);
}

TEST(VdbInfo, ReportsGridsCountsBoxesAndMetadata) {
  openvdb::initialize();
  auto grid = openvdb::FloatGrid::create(0.0f);
  grid->setName("droplets");
  grid->setGridClass(openvdb::GRID_LEVEL_SET);
  grid->setTransform(openvdb::math::Transform::createLinearTransform(0.5));
  auto acc = grid->getAccessor();
  acc.setValue(openvdb::Coord(1, 2, 3), 1.0f);
  acc.setValue(openvdb::Coord(4, 2, -1), 2.0f);
  acc.setValue(openvdb::Coord(2, 7, 0), 3.0f);
  grid->insertMeta("rivulet/frame", openvdb::Int32Metadata(12));
  grid->insertMeta("rivulet/dropsSide", openvdb::StringMetadata("near"));
  const fs::path file = temp_file("three.vdb");
  openvdb::MetaMap file_meta;
  file_meta.insertMeta("framesPerSecond", openvdb::DoubleMetadata(24.0));
  openvdb::io::File(file.string()).write({grid}, file_meta);

  const nlohmann::json info = vdb_file_info(file.string());
  fs::remove(file);
  EXPECT_EQ(info["format"], "OpenVDB");
  EXPECT_DOUBLE_EQ(info["metadata"]["framesPerSecond"].get<double>(), 24.0);
  ASSERT_EQ(info["grids"].size(), 1u);
  const nlohmann::json& g = info["grids"][0];
  EXPECT_EQ(g["name"], "droplets");
  EXPECT_EQ(g["valueType"], "float");
  EXPECT_EQ(g["class"], "level set");
  EXPECT_EQ(g["voxelSize"], nlohmann::json({0.5, 0.5, 0.5}));
  EXPECT_EQ(g["activeVoxels"], 3);
  EXPECT_EQ(g["indexBBox"]["min"], nlohmann::json({1, 2, -1}));
  EXPECT_EQ(g["indexBBox"]["max"], nlohmann::json({4, 7, 3}));
  // Cells of voxels 1..4 in x at 0.5 m: from (1 - 0.5) * 0.5 to (4 + 0.5) * 0.5.
  EXPECT_DOUBLE_EQ(g["worldBBox"]["min"][0].get<double>(), 0.25);
  EXPECT_DOUBLE_EQ(g["worldBBox"]["max"][0].get<double>(), 2.25);
  EXPECT_DOUBLE_EQ(g["worldBBox"]["min"][2].get<double>(), -0.75);
  EXPECT_DOUBLE_EQ(g["worldBBox"]["max"][2].get<double>(), 1.75);
  EXPECT_EQ(g["metadata"]["rivulet/frame"], 12);
  EXPECT_EQ(g["metadata"]["rivulet/dropsSide"], "near");
}

TEST(VdbInfo, NonVdbBytesAreRefusedNamingTheFile) {
  const fs::path file = temp_file("junk.vdb");
  std::ofstream(file, std::ios::binary) << std::string("\x20\x42\x44\x56\0\0\0\0garbage", 15);
  try {
    vdb_file_info(file.string());
    fs::remove(file);
    FAIL() << "garbage accepted as a VDB";
  } catch (const IoError& e) {
    fs::remove(file);
    EXPECT_NE(std::string(e.what()).find("junk.vdb"), std::string::npos) << e.what();
  }
}

// `info` and `comp` call a cut file the same: truncated, with the byte counts.
TEST(VdbInfo, ATruncatedFileIsCalledTruncated) {
  openvdb::initialize();
  auto grid = openvdb::FloatGrid::create(0.0f);
  grid->setName("droplets");
  auto acc = grid->getAccessor();
  for (int i = 0; i < 4000; ++i) acc.setValue(openvdb::Coord(i % 40, i / 40, i % 7), float(i));
  const fs::path whole = temp_file("whole.vdb"), cut = temp_file("cut.vdb");
  openvdb::io::File(whole.string()).write({grid});
  std::ifstream in(whole, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::ofstream(cut, std::ios::binary) << bytes.substr(0, bytes.size() / 2);
  std::string message = "no error";
  try {
    vdb_file_info(cut.string());
  } catch (const IoError& e) {
    message = e.what();
  }
  fs::remove(whole);
  fs::remove(cut);
  EXPECT_EQ(
      message.rfind("VDB '" + cut.string() + "' is truncated: grid 'droplets' ends at byte ", 0),
      0u)
      << message;
}

}  // namespace
}  // namespace rivulet::io
