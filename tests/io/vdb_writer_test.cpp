// The VDB file of one frame, read by clients no one here wrote: OpenVDB's reader (grids and
// metadata), `vdb_print -l` (the droplets level set) and Debian's pyopenvdb run by
// /usr/bin/python3 (tests/io/vdb_sdf_check.py: signed distance and the cap height on both faces).
#include "rivulet/io/vdb_writer.h"

#include <sys/wait.h>

#include <openvdb/openvdb.h>
#include <openvdb/points/PointCount.h>
#include <openvdb/points/PointDataGrid.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include <gtest/gtest.h>

#include "full_disk.h"
#include "rivulet/core/error.h"
#include "temp_dir_fixture.h"

namespace rivulet::io {
namespace {

namespace fs = std::filesystem;
constexpr double kPi = 3.14159265358979323846;

struct Output {
  int status = -1;
  std::string text;
};

/// Runs a shell command, stdout and stderr together.
Output run_shell(const std::string& cmd) {
  Output out;
  FILE* pipe = ::popen((cmd + " 2>&1").c_str(), "r");
  if (!pipe) return out;
  char buf[4096];
  std::size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, pipe)) > 0) out.text.append(buf, n);
  const int raw = ::pclose(pipe);
  out.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : 128 + WTERMSIG(raw);
  return out;
}

class VdbWriterTest : public TempDirTest {
 protected:
  AovHeader header(sim::DropsSide face) const {
    AovHeader h;
    h.frame = 1002;
    h.fps = 24;
    h.pane_width_m = 0.1;
    h.pane_height_m = 0.1;
    h.drops_side = face;
    h.glass_thickness_m = 5e-3;
    h.version = "0.1.0";
    h.config_hash = "0123456789abcdef";
    h.command_line = "rivulet sim --vdb d.####.vdb";
    return h;
  }
  std::vector<sim::Droplet> one_drop() const {
    sim::Droplet d;
    d.id = 42;
    d.x_m = 0.03;
    d.y_m = 0.07;
    d.vx_m_s = 0.002;
    d.volume_m3 = 10e-9;
    d.contact_angle_rad = kPi / 3;
    return {d};
  }
};

TEST_F(VdbWriterTest, GridsAndMetadataAsTheEXR) {
  const std::string path = (dir / "d.1002.vdb").string();
  VdbOptions o;
  o.velocity = true;
  o.points = true;
  write_vdb(path, one_drop(), header(sim::DropsSide::Far), o);
  // Nothing but the final file is left in the folder.
  int files = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++files;
  EXPECT_EQ(files, 1);

  openvdb::initialize();
  openvdb::io::File file(path);
  file.open();
  const auto meta = file.getMetadata();
  EXPECT_EQ(meta->metaValue<std::int32_t>("rivulet/frame"), 1002);
  EXPECT_EQ(meta->metaValue<std::string>("rivulet/dropsSide"), "far");
  EXPECT_DOUBLE_EQ(meta->metaValue<double>("rivulet/glassThickness"), 5e-3);
  EXPECT_EQ(meta->metaValue<openvdb::Vec2d>("rivulet/paneSize"), openvdb::Vec2d(0.1, 0.1));
  EXPECT_EQ(meta->metaValue<std::string>("rivulet/version"), "0.1.0");
  EXPECT_EQ(meta->metaValue<std::string>("rivulet/configHash"), "0123456789abcdef");
  EXPECT_EQ(meta->metaValue<std::string>("rivulet/commandLine"), "rivulet sim --vdb d.####.vdb");
  EXPECT_DOUBLE_EQ(meta->metaValue<double>("framesPerSecond"), 24.0);
  const auto grids = file.getGrids();
  ASSERT_EQ(grids->size(), 3u);
  std::map<std::string, openvdb::GridBase::Ptr> by_name;
  for (const auto& g : *grids) by_name[g->getName()] = g;
  ASSERT_EQ(by_name.count("droplets"), 1u);
  ASSERT_EQ(by_name.count("velocity"), 1u);
  ASSERT_EQ(by_name.count("drops"), 1u);
  EXPECT_EQ(by_name["droplets"]->getGridClass(), openvdb::GRID_LEVEL_SET);
  EXPECT_EQ(by_name["droplets"]->valueType(), "float");
  EXPECT_EQ(by_name["droplets"]->metaValue<std::string>("rivulet/dropsSide"), "far");
  EXPECT_EQ(by_name["velocity"]->valueType(), "vec3s");
  EXPECT_EQ(by_name["drops"]->valueType(), "ptdataidx32");
  EXPECT_EQ(by_name["drops"]->metaValue<std::int32_t>("rivulet/frame"), 1002);
}

TEST_F(VdbWriterTest, VdbPrintShowsTheDropletsLevelSet) {
  const std::string path = (dir / "d.0001.vdb").string();
  write_vdb(path, one_drop(), header(sim::DropsSide::Near));
  const Output out = run_shell("vdb_print -l '" + path + "'");
  ASSERT_EQ(out.status, 0) << out.text;
  EXPECT_NE(out.text.find("droplets"), std::string::npos) << out.text;
  EXPECT_NE(out.text.find("level set"), std::string::npos) << out.text;
  // 0.25 mm voxels, as vdb_print writes them.
  EXPECT_NE(out.text.find("0.00025"), std::string::npos) << out.text;
}

TEST_F(VdbWriterTest, PyopenvdbReadsTheSignedDistanceOnBothFaces) {
  if (!fs::exists("/usr/bin/python3")) GTEST_SKIP() << "/usr/bin/python3 not found";
  if (run_shell("/usr/bin/python3 -c 'import pyopenvdb'").status != 0)
    GTEST_SKIP() << "Debian's python3-openvdb is not installed";
  const double t = std::tan(kPi / 6);
  const double a = std::cbrt(10e-9 * 6 / (kPi * t * (3 + t * t))), h = a * t;
  for (const sim::DropsSide face : {sim::DropsSide::Near, sim::DropsSide::Far}) {
    const std::string side = sim::drops_side_name(face);
    const std::string path = (dir / ("d." + side + ".vdb")).string();
    write_vdb(path, one_drop(), header(face));
    std::ostringstream cmd;
    cmd.precision(17);
    cmd << "/usr/bin/python3 '" << RIVULET_SOURCE_DIR << "/tests/io/vdb_sdf_check.py' '" << path
        << "' 0.03 0.07 " << h << " " << a << " 0.00025 " << side << " 0.005";
    const Output out = run_shell(cmd.str());
    EXPECT_EQ(out.status, 0) << side << ": " << out.text;
    EXPECT_NE(out.text.find("droplets level set"), std::string::npos) << out.text;
  }
}

TEST_F(VdbWriterTest, AFullDiskIsAnIoErrorAndLeavesNoFileUnderTheFinalName) {
  const test::FullDisk disk(256);
  if (!disk.ok()) GTEST_SKIP() << disk.why();
  disk.fill();
  const std::string path = disk.path("d.0001.vdb");
  try {
    write_vdb(path, one_drop(), header(sim::DropsSide::Far));
    ADD_FAILURE() << "no error";
  } catch (const IoError& e) {
    EXPECT_EQ(std::string(e.what()), "cannot write VDB '" + path + "': No space left on device");
  }
  EXPECT_FALSE(fs::exists(path));
  for (const auto& entry : fs::directory_iterator(disk.path(""))) {
    EXPECT_EQ(entry.path().filename(), ".filler") << "a temporary was left: " << entry.path();
  }
}

// A drop that ran off the pane's bottom edge and is falling away (the simulation keeps it for
// its lifetime) is no water on the glass: neither the level set nor the points hold it.
TEST_F(VdbWriterTest, DropsThatLeftThePaneAreNotInTheVdb) {
  std::vector<sim::Droplet> drops = one_drop();
  sim::Droplet gone = drops.front();
  gone.id = 7;
  gone.x_m = 0.05;
  gone.y_m = -0.5;
  gone.off_pane_s = 0.3;
  drops.push_back(gone);
  const std::string path = (dir / "d.0001.vdb").string();
  VdbOptions o;
  o.points = true;
  write_vdb(path, drops, header(sim::DropsSide::Far), o);
  openvdb::initialize();
  openvdb::io::File file(path);
  file.open();
  const auto grid = openvdb::gridPtrCast<openvdb::FloatGrid>(file.readGrid("droplets"));
  ASSERT_TRUE(grid);
  const openvdb::BBoxd box = grid->transform().indexToWorld(grid->evalActiveVoxelBoundingBox());
  // The drop on the pane is a 10 uL cap (base radius ~2.6 mm) at y = 0.07 m: with the narrow
  // band, nothing reaches a centimetre below it, let alone 0.5 m below the pane.
  EXPECT_GT(box.min().y(), 0.06);
  const auto points = openvdb::gridPtrCast<openvdb::points::PointDataGrid>(file.readGrid("drops"));
  ASSERT_TRUE(points);
  EXPECT_EQ(openvdb::points::pointCount(points->tree()), 1u);
}

TEST_F(VdbWriterTest, MissingFolderIsAnIoErrorNamingThePath) {
  const std::string path = (dir / "missing" / "d.0001.vdb").string();
  try {
    write_vdb(path, one_drop(), header(sim::DropsSide::Far));
    FAIL() << "wrote into a missing folder";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace rivulet::io
