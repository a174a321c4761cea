// Reading one grid from memory (io/vdb_reader.h), checked against openvdb::io::File reading the
// same files: the same trees voxel for voxel, half-float files included; the grid asked for
// among several; and cut, foreign and empty files named as such.
#include "rivulet/io/vdb_reader.h"

#include <openvdb/io/Stream.h>
#include <openvdb/openvdb.h>
#include <openvdb/tools/LevelSetSphere.h>

#include <filesystem>
#include <fstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "rivulet/core/error.h"
#include "temp_dir_fixture.h"

namespace rivulet::io {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

class VdbReaderTest : public TempDirTest {
 protected:
  static openvdb::FloatGrid::Ptr sphere(const std::string& name, float radius, float voxel) {
    openvdb::initialize();
    auto g = openvdb::tools::createLevelSetSphere<openvdb::FloatGrid>(
        radius, openvdb::Vec3f(0.1f, -0.2f, 0.3f), voxel);
    g->setName(name);
    return g;
  }
  std::string write(const std::string& file, const openvdb::GridPtrVec& grids) const {
    const std::string p = (dir / file).string();
    openvdb::io::File(p).write(grids);
    return p;
  }
  // The grid as openvdb::io::File reads it, for reference.
  static openvdb::FloatGrid::Ptr read_with_file(const std::string& p, const std::string& name) {
    openvdb::io::File f(p);
    f.open(false);
    auto g = openvdb::gridPtrCast<openvdb::FloatGrid>(f.readGrid(name));
    f.close();
    return g;
  }
  // The IoError message of reading grid `name` of `p` (a test failure when there is none).
  static std::string io_error(const std::string& p, const std::string& name) {
    try {
      read_vdb_grid(p, name);
      ADD_FAILURE() << "grid '" << name << "' of " << p << " was read";
    } catch (const IoError& e) {
      return e.what();
    }
    return "";
  }
  static void expect_same(const openvdb::FloatGrid& a, const openvdb::FloatGrid& b) {
    ASSERT_EQ(a.activeVoxelCount(), b.activeVoxelCount());
    ASSERT_EQ(a.tree().leafCount(), b.tree().leafCount());
    EXPECT_EQ(a.background(), b.background());
    EXPECT_EQ(a.getGridClass(), b.getGridClass());
    EXPECT_EQ(a.transform(), b.transform());
    auto acc = b.getConstAccessor();
    std::size_t n = 0;
    for (auto it = a.cbeginValueOn(); it; ++it, ++n) {
      ASSERT_TRUE(acc.isValueOn(it.getCoord())) << it.getCoord();
      ASSERT_EQ(*it, acc.getValue(it.getCoord())) << it.getCoord();
    }
    EXPECT_EQ(n, a.activeVoxelCount());
  }
};

TEST_F(VdbReaderTest, ReadsTheSameTreeAsOpenVdbsFileReader) {
  for (const bool half : {false, true}) {
    auto g = sphere("droplets", 0.5f, 0.02f);
    g->setSaveFloatAsHalf(half);
    const std::string p = write(half ? "half.vdb" : "float.vdb", {g});
    auto ours = openvdb::gridPtrCast<openvdb::FloatGrid>(read_vdb_grid(p, "droplets"));
    ASSERT_TRUE(ours);
    EXPECT_EQ(ours->getName(), "droplets");
    expect_same(*ours, *read_with_file(p, "droplets"));
    if (!half) expect_same(*ours, *g);  // half floats round; full floats come back exact
  }
}

TEST_F(VdbReaderTest, PicksTheGridAskedForAndListsTheOthersWhenItIsAbsent) {
  auto a = sphere("first", 0.3f, 0.05f), b = sphere("droplets", 0.6f, 0.04f);
  auto c = sphere("last", 0.2f, 0.05f);
  const std::string p = write("three.vdb", {a, b, c});
  auto ours = openvdb::gridPtrCast<openvdb::FloatGrid>(read_vdb_grid(p, "droplets"));
  ASSERT_TRUE(ours);
  expect_same(*ours, *b);
  auto last = openvdb::gridPtrCast<openvdb::FloatGrid>(read_vdb_grid(p, "last"));
  ASSERT_TRUE(last);
  expect_same(*last, *c);
  const std::string m = io_error(p, "velocity");
  EXPECT_THAT(m, HasSubstr("three.vdb"));
  EXPECT_THAT(m, HasSubstr("no grid 'velocity'"));
  EXPECT_THAT(m, HasSubstr("first, droplets, last"));
}

TEST_F(VdbReaderTest, ACutFileIsNamedAsCutAtAnyLength) {
  const std::string p = write("whole.vdb", {sphere("droplets", 0.5f, 0.02f)});
  const auto size = fs::file_size(p);
  std::ifstream in(p, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  // From inside the header to one byte short: every cut is an IoError naming the file.
  for (const double keep : {0.0005, 0.01, 0.1, 0.5, 0.9, 0.999}) {
    const auto n = static_cast<std::size_t>(keep * static_cast<double>(size));
    const std::string cut = (dir / "cut.vdb").string();
    std::ofstream(cut, std::ios::binary).write(bytes.data(), static_cast<std::streamsize>(n));
    const std::string m = io_error(cut, "droplets");
    EXPECT_THAT(m, HasSubstr("cut.vdb")) << n << " of " << size << " bytes";
    EXPECT_LT(m.size(), 300u) << "the message is a sentence, not OpenVDB reading garbage";
    if (n > 1000) {
      EXPECT_THAT(m, HasSubstr("truncated")) << n;
    }
  }
  {
    const std::string cut = (dir / "cut.vdb").string();
    std::ofstream(cut, std::ios::binary)
        .write(bytes.data(), static_cast<std::streamsize>(size - 1));
    EXPECT_THROW(read_vdb_grid(cut, "droplets"), IoError);
  }
}

// A damaged length of a grid's name or type (found by the VDB fuzz target) made OpenVDB allocate
// gigabytes and copy them into an exception's message: a minute and 2 GB for `rivulet info`.
TEST_F(VdbReaderTest, ANameLongerThanTheFileIsNamedBeforeItIsRead) {
  const std::string p = write("names.vdb", {sphere("fuzzgrid", 0.5f, 0.1f)});
  std::ifstream in(p, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::size_t at = bytes.find(std::string("\x08\0\0\0fuzzgrid", 12));
  ASSERT_NE(at, std::string::npos);
  const std::size_t type_at = at + 12;  // the type name's length follows the unique name
  for (const std::size_t field : {at, type_at}) {
    std::string damaged = bytes;
    damaged.replace(field, 4, std::string("\xff\xff\xff\x7f", 4));
    const std::string cut = (dir / "damaged.vdb").string();
    std::ofstream(cut, std::ios::binary) << damaged;
    const std::string m = io_error(cut, "fuzzgrid");
    EXPECT_THAT(m, HasSubstr("VDB '" + cut + "' is damaged: grid 0 has a name of 2147483647 bytes"))
        << m;
  }
}

// The same for a metadata value (found by the fuzz target: info copied gigabytes for a minute).
TEST_F(VdbReaderTest, AMetadataValueLongerThanTheFileIsNamedBeforeItIsRead) {
  const std::string p = (dir / "meta.vdb").string();
  openvdb::MetaMap meta;
  meta.insertMeta("rivulet/version", openvdb::StringMetadata("0.1.0"));
  openvdb::io::File(p).write({sphere("droplets", 0.5f, 0.1f)}, meta);
  std::ifstream in(p, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string entry("\x0f\0\0\0rivulet/version\x06\0\0\0string", 29);
  const std::size_t at = bytes.find(entry);
  ASSERT_NE(at, std::string::npos);
  bytes.replace(at + entry.size(), 4, std::string("\xff\xff\xff\x7f", 4));
  const std::string damaged = (dir / "damaged-meta.vdb").string();
  std::ofstream(damaged, std::ios::binary) << bytes;
  EXPECT_THAT(io_error(damaged, "droplets"),
              HasSubstr("VDB '" + damaged +
                        "' is damaged: metadata entry 0 of 1 has a value of "
                        "2147483647 bytes"));
}

TEST_F(VdbReaderTest, EmptyMissingAndForeignFilesAreNamed) {
  const std::string empty = (dir / "empty.vdb").string();
  std::ofstream(empty).close();
  const std::string text = (dir / "text.vdb").string();
  std::ofstream(text) << "this is not a level set, it is a sentence long enough for a header\n";
  for (const std::string& p : {empty, text, (dir / "absent.vdb").string()}) {
    EXPECT_THAT(io_error(p, "droplets"), HasSubstr(fs::path(p).filename().string()));
  }
}

TEST_F(VdbReaderTest, AFileWrittenAsAStreamIsReadToo) {
  // openvdb::io::Stream writes no grid offsets; such a file is read grid after grid.
  const std::string p = (dir / "stream.vdb").string();
  auto a = sphere("first", 0.3f, 0.05f), b = sphere("droplets", 0.5f, 0.05f);
  {
    std::ofstream out(p, std::ios::binary);
    openvdb::io::Stream(out).write(openvdb::GridCPtrVec{a, b});
  }
  auto ours = openvdb::gridPtrCast<openvdb::FloatGrid>(read_vdb_grid(p, "droplets"));
  ASSERT_TRUE(ours);
  expect_same(*ours, *b);
  EXPECT_THAT(io_error(p, "velocity"),
              HasSubstr("no grid 'velocity' (it has: droplets, first)"));  // sorted
}

TEST_F(VdbReaderTest, AnInstancedGridComesWithTheTreeItShares) {
  // Two grids sharing one tree: openvdb::io::File writes the second as an instance of the first.
  auto a = sphere("first", 0.4f, 0.05f);
  openvdb::FloatGrid::Ptr b = a->copy();  // shares the tree
  b->setName("droplets");
  const std::string p = write("instanced.vdb", {a, b});
  auto ours = openvdb::gridPtrCast<openvdb::FloatGrid>(read_vdb_grid(p, "droplets"));
  ASSERT_TRUE(ours);
  EXPECT_EQ(ours->getName(), "droplets");
  expect_same(*ours, *a);
  // The grid whose tree it shares reads too.
  auto first = openvdb::gridPtrCast<openvdb::FloatGrid>(read_vdb_grid(p, "first"));
  ASSERT_TRUE(first);
  expect_same(*first, *a);
}

}  // namespace
}  // namespace rivulet::io
