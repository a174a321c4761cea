// `rivulet sim --vdb` as users run it, read by clients no one here wrote: vdb_print -l and
// Debian's pyopenvdb (tests/io/vdb_sdf_check.py) on both glass faces; outputs checked before the
// simulation; `rivulet info` ties the VDB to its config by hash.
#include <cmath>
#include <filesystem>
#include <string>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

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
  EXPECT_EQ(r.status, 1) << r.output;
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
    EXPECT_EQ(r.status, 1) << r.output;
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

}  // namespace
}  // namespace rivulet::test
