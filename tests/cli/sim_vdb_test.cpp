// `rivulet sim --vdb` as users run it, read by clients no one here wrote: vdb_print -l and
// Debian's pyopenvdb (tests/io/vdb_sdf_check.py) on both glass faces; outputs checked before the
// simulation; `rivulet info` ties the VDB to its config by hash.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <openvdb/openvdb.h>
#include <openvdb/points/PointAttribute.h>
#include <openvdb/points/PointCount.h>
#include <openvdb/points/PointDataGrid.h>

#include "shell_run.h"

namespace rivulet::test {
namespace {

namespace fs = std::filesystem;
constexpr double kPi = 3.14159265358979323846;

/// One 10 uL drop with a 60 degree contact angle at (0.03, 0.07) on a flat 10 cm pane.
std::string config(const std::string& side) {
  return fmt::format(
      "seed: 1\ntime: {{ fps: 24, substeps: 8 }}\n"
      "pane: {{ width_m: 0.1, height_m: 0.1, tilt_deg: 0, drops_side: {} }}\n"
      "surface: {{ advancing_deg: 61, receding_deg: 59, aff: 5.0, roughness: 0.0, grid: [10, 10] "
      "}}\nrain: {{ rate_mm_h: 0 }}\nwind: {{ vector_m_s: [0, 0] }}\n"
      "environment: {{ humidity: 1.0 }}\ndrops:\n  - {{ x_m: 0.03, y_m: 0.07, volume_ul: 10 }}\n",
      side);
}

TEST(SimVdb, BothFacesReadByVdbPrintAndPyopenvdb) {
  const bool python = run_shell("/usr/bin/python3 -c 'import pyopenvdb'", "/").status == 0;
  const double t = std::tan(kPi / 6);
  const double a = std::cbrt(10e-9 * 6 / (kPi * t * (3 + t * t))), h = a * t;
  for (const std::string side : {"near", "far"}) {
    TempDir dir("sim-vdb-" + side);
    const std::string script = fmt::format(
        "cat > c.yaml <<'EOF'\n{}EOF\n"
        "rivulet sim --config c.yaml --frames 1-2 --vdb out.####.vdb --voxel-mm 0.25\n"
        "vdb_print -l out.0002.vdb\n",
        config(side));
    const ShellResult r = run_shell(script, dir.path());
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_TRUE(fs::exists(dir.path() / "out.0001.vdb"));
    EXPECT_NE(r.output.find("Name: droplets"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("class: level set"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("rivulet/dropsSide: " + side), std::string::npos) << r.output;
    if (!python) continue;
    const ShellResult py = run_shell(
        fmt::format("/usr/bin/python3 '{}/tests/io/vdb_sdf_check.py' out.0002.vdb 0.03 0.07 {:.9g} "
                    "{:.9g} 0.00025 {} 0.005",
                    RIVULET_SOURCE_DIR, h, a, side),
        dir.path());
    EXPECT_EQ(py.status, 0) << side << ": " << py.output;
  }
  if (!python) GTEST_SKIP() << "Debian's python3-openvdb is not installed (vdb_print checked)";
}

TEST(SimVdb, AnUnwritableFolderIsReportedBeforeTheSimulation) {
  // A folder that cannot be made: its parent is a file (missing folders are made).
  TempDir dir("sim-vdb-missing");
  const ShellResult r = run_shell(
      fmt::format("cat > c.yaml <<'EOF'\n{}EOF\n"
                  "rivulet sim --config c.yaml --frames 1-200 --vdb c.yaml/out.####.vdb\n",
                  config("far")),
      dir.path());
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("--vdb"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("c.yaml/out.0001.vdb"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("frame 1/"), std::string::npos) << "simulated before checking\n"
                                                          << r.output;
}

TEST(SimVdb, VdbOptionsWithoutVdbAreRefused) {
  TempDir dir("sim-vdb-usage");
  const ShellResult r =
      run_shell(fmt::format("cat > c.yaml <<'EOF'\n{}EOF\n"
                            "rivulet sim --config c.yaml --frames 1 --voxel-mm 0.5\n",
                            config("far")),
                dir.path());
  EXPECT_EQ(r.status, 2) << r.output;  // a usage error
  EXPECT_NE(r.output.find("need --vdb"), std::string::npos) << r.output;
}

// 0 no longer stands for the default, and the smallest voxel is one OpenVDB takes.
TEST(SimVdb, AVoxelSizeOutsideTheRangeIsRefusedByName) {
  TempDir dir("sim-vdb-voxel");
  for (const char* voxel : {"0", "0.002"}) {
    const ShellResult r = run_shell(
        fmt::format("cat > c.yaml <<'EOF'\n{}EOF\n"
                    "rivulet sim --config c.yaml --frames 1 --vdb v.####.vdb --voxel-mm {}\n",
                    config("far"), voxel),
        dir.path());
    EXPECT_EQ(r.status, 2) << r.output;  // a usage error
    EXPECT_NE(r.output.find(
                  fmt::format("--voxel-mm {}: expected a voxel size from 0.02 to 100 mm", voxel)),
              std::string::npos)
        << r.output;
    EXPECT_FALSE(fs::exists(dir.path() / "v.0001.vdb"));
  }
  const ShellResult smallest = run_shell(
      fmt::format("cat > c.yaml <<'EOF'\n{}EOF\n"
                  "rivulet sim --config c.yaml --frames 1 --vdb v.####.vdb --voxel-mm 0.02 -q\n",
                  config("far")),
      dir.path());
  EXPECT_EQ(smallest.status, 0) << smallest.output;
  EXPECT_TRUE(fs::exists(dir.path() / "v.0001.vdb"));
}

TEST(SimVdb, InfoTiesTheVdbToItsConfigByHash) {
  TempDir dir("sim-vdb-info");
  const ShellResult r = run_shell(
      fmt::format("cat > c.yaml <<'EOF'\n{}EOF\n"
                  "rivulet sim --config c.yaml --frames 1 --vdb out.####.vdb --vdb-points "
                  "--vdb-velocity >/dev/null 2>&1\n"
                  "rivulet info --json-stdout c.yaml out.0001.vdb\n",
                  config("near")),
      dir.path());
  ASSERT_EQ(r.status, 0) << r.output;
  const nlohmann::json reports = nlohmann::json::parse(r.output);
  ASSERT_EQ(reports.size(), 2u);
  const std::string hash = reports[0]["hash"];
  const nlohmann::json& vdb = reports[1];
  EXPECT_EQ(vdb["metadata"]["rivulet/configHash"], hash);
  ASSERT_EQ(vdb["grids"].size(), 3u);
  for (const auto& g : vdb["grids"]) {
    if (g["name"] == "droplets") {
      EXPECT_EQ(g["class"], "level set");
      EXPECT_DOUBLE_EQ(g["voxelSize"][0].get<double>(), 0.25e-3);
      EXPECT_GT(g["activeVoxels"].get<long long>(), 1000);
    } else if (g["name"] == "drops") {
      EXPECT_EQ(g["points"], 1);
      EXPECT_EQ(g["attributes"].size(), 4u);  // P, id, v, volume
    } else {
      EXPECT_EQ(g["name"], "velocity");
    }
  }
}

// --vdb-names houdini: the velocity grid is `vel` and the points carry `pscale`, the contact
// radius of each drop (a = 2.149 mm for the 10 uL drop at 60 degrees).
TEST(SimVdb, HoudiniNamesVelAndPscale) {
  TempDir dir("sim-vdb-houdini");
  const ShellResult r = run_shell(
      fmt::format("cat > c.yaml <<'EOF'\n{}EOF\n"
                  "rivulet sim --config c.yaml --frames 1 --vdb out.####.vdb --vdb-points "
                  "--vdb-velocity --vdb-names houdini -q\n",
                  config("far")),
      dir.path());
  ASSERT_EQ(r.status, 0) << r.output;
  openvdb::initialize();
  openvdb::io::File file((dir.path() / "out.0001.vdb").string());
  file.open();
  std::vector<std::string> names;
  for (auto it = file.beginName(); it != file.endName(); ++it) names.push_back(it.gridName());
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, (std::vector<std::string>{"droplets", "drops", "vel"}));
  const auto points = openvdb::gridPtrCast<openvdb::points::PointDataGrid>(file.readGrid("drops"));
  ASSERT_TRUE(points);
  auto leaf = points->tree().cbeginLeaf();
  ASSERT_TRUE(leaf);
  const auto& descriptor = leaf->attributeSet().descriptor();
  ASSERT_NE(descriptor.find("pscale"), openvdb::points::AttributeSet::INVALID_POS);
  openvdb::points::AttributeHandle<float> pscale(leaf->constAttributeArray("pscale"));
  const double t = std::tan(kPi / 6);
  const double a = std::cbrt(10e-9 * 6 / (kPi * t * (3 + t * t)));
  EXPECT_NEAR(pscale.get(0), a, 0.02 * a);
}

// Debian's pyopenvdb (10.0) has no Python type for PointDataGrid: it reads the level set and the
// velocity grid by name, and readAll works on files without --vdb-points, but raises on a file
// with the `drops` points, as docs/vdb-spec.md says.
TEST(SimVdb, WhatDebiansPyopenvdbReads) {
  if (run_shell("/usr/bin/python3 -c 'import pyopenvdb'", "/").status != 0)
    GTEST_SKIP() << "Debian's python3-openvdb is not installed";
  TempDir dir("sim-vdb-pyopenvdb");
  const ShellResult r = run_shell(
      fmt::format("cat > c.yaml <<'EOF'\n{}EOF\n"
                  "rivulet sim --config c.yaml --frames 1 --vdb plain.####.vdb --vdb-velocity -q\n"
                  "rivulet sim --config c.yaml --frames 1 --vdb pts.####.vdb --vdb-velocity "
                  "--vdb-points -q\n"
                  "/usr/bin/python3 - <<'PY'\n"
                  "import pyopenvdb as vdb\n"
                  "grids, meta = vdb.readAll('plain.0001.vdb')\n"
                  "print('plain', sorted(g.name for g in grids), meta['rivulet/dropsSide'])\n"
                  "g = vdb.read('pts.0001.vdb', 'droplets')\n"
                  "print('droplets', g.gridClass, g.activeVoxelCount() > 1000)\n"
                  "print('velocity', vdb.read('pts.0001.vdb', 'velocity').valueTypeName)\n"
                  "print('file metadata', vdb.readMetadata('pts.0001.vdb')['rivulet/frame'])\n"
                  "try:\n"
                  "    vdb.readAll('pts.0001.vdb')\n"
                  "    print('readAll read the points')\n"
                  "except Exception as e:\n"
                  "    print('readAll raises', type(e).__name__)\n"
                  "PY\n",
                  config("far")),
      dir.path());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("plain ['droplets', 'velocity'] far"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("droplets level set True"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("velocity vec3s"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("file metadata 1"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("readAll raises"), std::string::npos) << r.output;
}

// A big drop on a small window runs off its bottom edge and falls away (kept for a lifetime of
// 10 s): from then on the VDB holds nothing below the pane, and no points.
TEST(SimVdb, OnlyWaterOnTheGlassIsInTheVdb) {
  TempDir dir("sim-vdb-off-pane");
  const ShellResult r = run_shell(
      "cat > c.yaml <<'EOF'\n"
      "seed: 1\npane: { width_m: 0.05, height_m: 0.05, tilt_deg: 90 }\n"
      "surface: { advancing_deg: 40, receding_deg: 30, heterogeneity: 0, bead_fraction: 0 }\n"
      "environment: { humidity: 1.0 }\nretire: { lifetime_s: 10 }\n"
      "drops: [ { x_m: 0.025, y_m: 0.012, volume_ul: 60 } ]\n"
      "EOF\n"
      "rivulet sim --config c.yaml --frames 1-24 --vdb v.####.vdb --vdb-points --points "
      "p.####.csv -q\n"
      "rivulet info --json-stdout v.0024.vdb\n",
      dir.path());
  ASSERT_EQ(r.status, 0) << r.output;
  // The drop has left: its centre in the CSV (which lists every simulated drop) is below 0.
  const std::string csv = read_text(dir.path() / "p.0024.csv");
  const std::size_t row = csv.find('\n') + 1;
  ASSERT_LT(row, csv.size()) << csv;
  const double y_m = std::stod(csv.substr(csv.find(',', csv.find(',', row) + 1) + 1));
  ASSERT_LT(y_m, -0.01) << csv;
  const nlohmann::json reports = nlohmann::json::parse(r.output.substr(r.output.find('[')));
  for (const auto& g : reports[0]["grids"]) {
    if (g["name"] == "droplets") {
      EXPECT_EQ(g["activeVoxels"].get<long long>(), 0) << g.dump();
    } else if (g["name"] == "drops") {
      EXPECT_EQ(g["points"], 0) << g.dump();
    }
  }
}

}  // namespace
}  // namespace rivulet::test
