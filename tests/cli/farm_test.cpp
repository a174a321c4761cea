// `rivulet farm` as a pipeline TD runs it: the job graph it plans, bad input refused before
// anything is written or submitted, and a shot through `--scheduler local` and through a real
// one-node Slurm cluster (tests/cli/slurm_test_cluster.sh, started and stopped here) whose AOVs,
// VDBs and comp frames are compared with one machine's `rivulet sim` and `rivulet comp` by
// readers no one here wrote (tests/cli/farm_compare.py: OpenImageIO, pyopenvdb).
#include <filesystem>
#include <string>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "shell_run.h"

namespace rivulet::test {
namespace {

namespace fs = std::filesystem;

/// A rainy 32 x 18 cm window (16:9, as the plate), wet from frame 1.
constexpr const char* kSimYaml =
    "extends: clean-glass\n"
    "seed: 7\n"
    "time: { fps: 24, start_frame: 1, preroll_s: 1 }\n"
    "pane: { width_m: 0.32, height_m: 0.18 }\n"
    "rain: { rate_mm_h: 40 }\n";

struct ShotSpec {
  int frames = 48;
  int plate_frames = 48;
  int chunk = 8;
  std::string resolution = "640x360";
  std::string review = "{ display: sRGB - Display, view: ACES 1.0 - SDR Video, movie: false }";
};

std::string shot_yaml(const ShotSpec& s) {
  return fmt::format(
      "shot: {{ name: rain, frames: 1-{} }}\n"
      "sim: {{ config: sim.yaml }}\n"
      "outputs: {{ folder: render, resolution: {}, voxel_mm: 0.5 }}\n"
      "plate: {{ path: plate/plate.####.exr, colorspace: ACEScg }}\n"
      "comp: {{ mode: refract, trails: 6 }}\n"
      "review: {}\n"
      "farm: {{ chunk: {} }}\n",
      s.frames, s.resolution, s.review, s.chunk);
}

/// Writes sim.yaml, shot.yaml and a checker plate (oiiotool; its # is four digits).
std::string setup_script(const ShotSpec& s) {
  const auto [w, h] = std::pair{s.resolution.substr(0, s.resolution.find('x')),
                                s.resolution.substr(s.resolution.find('x') + 1)};
  return fmt::format(
      "cat > sim.yaml <<'EOF'\n{}EOF\ncat > shot.yaml <<'EOF'\n{}EOF\n"
      "mkdir -p plate\n"
      "oiiotool --frames 1-{} --pattern checker:width=16:height=16:color1=0.8,0.6,0.3 {}x{} 3 "
      "-d half -o plate/plate.#.exr\n",
      kSimYaml, shot_yaml(s), s.plate_frames, w, h);
}

/// The same shot on one machine, in one process per command, into ref/.
std::string reference_script(const ShotSpec& s) {
  return fmt::format(
      "rivulet -q sim --config sim.yaml --frames 1-{0} --aov ref/aov/rain.####.exr "
      "--resolution {1} --compression zip --vdb ref/vdb/rain.####.vdb --voxel-mm 0.5\n"
      "rivulet -q comp --plate plate/plate.####.exr --plate-colorspace ACEScg --aov "
      "ref/aov/rain.####.exr --mode refract --out ref/comp/rain.####.exr --frames 1-{0} "
      "--trails 6\n",
      s.frames, s.resolution);
}

std::string compare_script() {
  return fmt::format("/usr/bin/python3 '{}/tests/cli/farm_compare.py' ref render aov vdb comp\n",
                     RIVULET_SOURCE_DIR);
}

bool python_readers() {
  return run_shell("/usr/bin/python3 -c 'import OpenImageIO, pyopenvdb, numpy'", "/").status == 0;
}

TEST(Farm, PlanPrintsTheGraphAndWritesNothing) {
  TempDir dir("farm-plan");
  ShotSpec spec;
  spec.frames = spec.plate_frames = 20;
  ASSERT_EQ(run_shell(setup_script(spec), dir.path()).status, 0);
  const ShellResult r =
      run_shell("rivulet --json plan.json farm plan shot.yaml --job-dir job", dir.path());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_FALSE(fs::exists(dir.path() / "job"));
  EXPECT_NE(r.output.find("2. outputs: 3 tasks, after sim (afterok)"), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("outputs.2    frames 17-20"), std::string::npos) << r.output;
  const nlohmann::json m = nlohmann::json::parse(read_text(dir.path() / "plan.json"));
  ASSERT_EQ(m["stages"].size(), 4u);
  const std::vector<std::string> names = {"sim", "outputs", "comp", "review"};
  for (std::size_t i = 0; i < names.size(); ++i) EXPECT_EQ(m["stages"][i]["name"], names[i]);
  // The sim writes a checkpoint before each chunk but the first: after frames 8 and 16.
  const nlohmann::json& sim = m["stages"][0]["tasks"][0];
  ASSERT_EQ(sim["outputs"].size(), 2u);
  EXPECT_EQ(sim["outputs"][0]["frame"], 8);
  EXPECT_EQ(sim["outputs"][1]["frame"], 16);
  // The third outputs chunk resumes from the frame-16 checkpoint: 4 frames, an AOV and a VDB each.
  const nlohmann::json& out2 = m["stages"][1]["tasks"][2];
  EXPECT_EQ(out2["frames"], nlohmann::json({17, 20}));
  EXPECT_EQ(out2["outputs"].size(), 8u);
  const std::string command = out2["command"].dump();
  EXPECT_NE(
      command.find("\"--resume\",\"" + (dir.path() / "job/checkpoints/rain.0016.ckpt").string()),
      std::string::npos)
      << command;
  EXPECT_EQ(m["stages"][2]["after"], nlohmann::json({"outputs"}));
  EXPECT_EQ(m["stages"][3]["tasks"][0]["frames"], nlohmann::json({1, 20}));
}

TEST(Farm, ABadShotKeyIsNamedWithFileLineAndColumn) {
  TempDir dir("farm-badkey");
  ShotSpec spec;
  spec.frames = spec.plate_frames = 2;
  spec.review = "{ display: sRGB - Display, contact_sheets: false }";
  ASSERT_EQ(run_shell(setup_script(spec), dir.path()).status, 0);
  const ShellResult r =
      run_shell("rivulet farm submit shot.yaml --scheduler local --job-dir job", dir.path());
  EXPECT_NE(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("shot.yaml:6:36: unknown key 'review.contact_sheets'; did you mean "
                          "'review.contact_sheet'?"),
            std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(dir.path() / "job"));
  EXPECT_FALSE(fs::exists(dir.path() / "render"));
}

TEST(Farm, APlateThatDoesNotCoverTheFramesIsRefused) {
  TempDir dir("farm-plate");
  ShotSpec spec;
  spec.frames = 12;
  spec.plate_frames = 10;
  spec.resolution = "64x36";
  ASSERT_EQ(run_shell(setup_script(spec), dir.path()).status, 0);
  const ShellResult r =
      run_shell("rivulet farm submit shot.yaml --scheduler local --job-dir job", dir.path());
  EXPECT_NE(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("shot.yaml:4:16: plate.path '" +
                          (dir.path() / "plate/plate.####.exr").string() +
                          "' does not cover the shot's frames 1-12: 2 of them missing (first "
                          "11); frames on disk: 1-10"),
            std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(dir.path() / "job"));
}

TEST(Farm, NoReachableSlurmIsAnErrorNamingSlurmConfAndSbatch) {
  TempDir dir("farm-noslurm");
  ShotSpec spec;
  spec.frames = spec.plate_frames = 2;
  spec.resolution = "64x36";
  ASSERT_EQ(run_shell(setup_script(spec), dir.path()).status, 0);
  const bool have_sbatch = run_shell("command -v sbatch", "/").status == 0;
  if (have_sbatch) {
    const ShellResult r = run_shell(
        "SLURM_CONF=/nonexistent/slurm.conf rivulet farm submit shot.yaml --scheduler slurm "
        "--job-dir job",
        dir.path());
    EXPECT_NE(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("--scheduler slurm: no reachable Slurm: /nonexistent/slurm.conf "
                            "does not exist (SLURM_CONF); set SLURM_CONF"),
              std::string::npos)
        << r.output;
    EXPECT_FALSE(fs::exists(dir.path() / "job"));
  }
  // Without sbatch on PATH: named, and without --scheduler the shot runs here, as stderr says.
  const std::string path =
      fmt::format("PATH='{}':/usr/bin/nonexistent:/bin/nonexistent", rivulet_bin_dir());
  const std::string bins =
      "mkdir -p bin && for t in bash seq hostname date oiiotool timeout; do "
      "ln -sf \"$(command -v $t)\" bin/$t; done\n";
  const ShellResult r = run_shell(
      bins + "PATH=\"$PWD/bin:" + rivulet_bin_dir() +
          "\" rivulet farm submit shot.yaml --scheduler slurm --job-dir job || echo status=$?\n" +
          "PATH=\"$PWD/bin:" + rivulet_bin_dir() +
          "\" rivulet farm submit shot.yaml --set review.enabled=false --job-dir job2\n",
      dir.path());
  EXPECT_NE(r.output.find("--scheduler slurm: sbatch is not on PATH"), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("status=1"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("rivulet farm: sbatch is not on PATH: running the shot on this "
                          "machine (--scheduler local"),
            std::string::npos)
      << r.output;
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(fs::exists(dir.path() / "render/comp/rain.0002.exr")) << r.output;
}

// The Done-when shot: 48 frames at 640x360, refract, chunks of 8, on 2 local workers.
TEST(Farm, LongLocalSchedulerMatchesOneMachine) {
  if (!python_readers()) GTEST_SKIP() << "needs /usr/bin/python3 with OpenImageIO and pyopenvdb";
  TempDir dir("farm-local");
  const ShotSpec spec;
  ASSERT_EQ(run_shell(setup_script(spec), dir.path()).status, 0);
  const ShellResult ref = run_shell(reference_script(spec), dir.path());
  ASSERT_EQ(ref.status, 0) << ref.output;
  const ShellResult r = run_shell(
      "rivulet farm submit shot.yaml --scheduler local --workers 2 --job-dir job\n"
      "rivulet farm status job\n" +
          compare_script(),
      dir.path());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("identical: aov: 48 files"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("identical: vdb: 48 files"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("identical: comp: 48 files"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("comp         48     48      0       0       0"), std::string::npos)
      << r.output;
  EXPECT_TRUE(fs::exists(dir.path() / "render/review/rain.contact.png"));
  // One parseable line per frame in each task's log.
  const std::string log = read_text(dir.path() / "job/logs/comp.1.log");
  EXPECT_NE(log.find("rivulet comp: frame 12 (12/48) "), std::string::npos) << log;
  EXPECT_NE(log.find(" s " + (dir.path() / "render/comp/rain.0012.exr").string()),
            std::string::npos)
      << log;
}

/// The test cluster's SLURM_CONF; the cluster stops when this goes.
class SlurmCluster {
 public:
  explicit SlurmCluster(const fs::path& dir) : dir_(dir) {
    const ShellResult r =
        run_shell(fmt::format("bash '{}/tests/cli/slurm_test_cluster.sh' start '{}'",
                              RIVULET_SOURCE_DIR, dir_.string()),
                  "/");
    started_ = r.status == 0;
    output_ = r.output;
  }
  ~SlurmCluster() {
    run_shell(fmt::format("bash '{}/tests/cli/slurm_test_cluster.sh' stop '{}'", RIVULET_SOURCE_DIR,
                          dir_.string()),
              "/");
  }
  SlurmCluster(const SlurmCluster&) = delete;
  SlurmCluster& operator=(const SlurmCluster&) = delete;
  bool started() const { return started_; }
  const std::string& output() const { return output_; }
  std::string env() const { return "export SLURM_CONF='" + (dir_ / "slurm.conf").string() + "'\n"; }

 private:
  fs::path dir_;
  bool started_ = false;
  std::string output_;
};

/// Shell: waits (at most 10 minutes) until none of the cluster's jobs is queued.
constexpr const char* kWaitForEmptyQueue =
    "for i in $(seq 1 1200); do [ -z \"$(squeue --noheader)\" ] && break; sleep 0.5; done\n";

// The same shot through Slurm: one outputs task cancelled mid-run, status shows it, resume
// completes the shot, and every output equals one machine's.
TEST(Farm, LongSlurmMatchesOneMachineAndResumesACancelledTask) {
  if (run_shell("command -v slurmctld && command -v slurmd && command -v sbatch", "/").status !=
      0) {
    GTEST_SKIP() << "Debian's slurm-wlm is not installed (scripts/install-deps.sh)";
  }
  if (!python_readers()) GTEST_SKIP() << "needs /usr/bin/python3 with OpenImageIO and pyopenvdb";
  TempDir dir("farm-slurm");
  const SlurmCluster cluster(dir.path() / "cluster");
  ASSERT_TRUE(cluster.started()) << cluster.output();
  const ShotSpec spec;
  ASSERT_EQ(run_shell(setup_script(spec), dir.path()).status, 0);
  const ShellResult ref = run_shell(reference_script(spec), dir.path());
  ASSERT_EQ(ref.status, 0) << ref.output;
  // Cancel outputs task 2 as soon as it runs; its dependents are then never run.
  const ShellResult r = run_shell(
      cluster.env() +
          "rivulet farm submit shot.yaml --scheduler slurm --throttle 2 --job-dir job\n"
          "job=$(/usr/bin/python3 -c \"import json; print([s['jobId'] for s in "
          "json.load(open('job/submissions.json'))['submissions'] if s['stage'] == "
          "'outputs'][0])\")\n"
          "for i in $(seq 1 600); do\n"
          "  squeue --noheader --array --format='%F_%K %T' | grep -q \"^${job}_2 RUNNING\" && "
          "break\n"
          "  sleep 0.2\n"
          "done\n"
          "scancel \"${job}_2\"\n" +
          kWaitForEmptyQueue + "echo '--- status after the cancel'\nrivulet farm status job\n" +
          "rivulet farm resume job\n" + kWaitForEmptyQueue +
          "echo '--- status after the resume'\nrivulet farm status job\n" + compare_script(),
      dir.path());
  ASSERT_EQ(r.status, 0) << r.output;
  const std::string before = r.output.substr(0, r.output.find("--- status after the resume"));
  EXPECT_NE(before.find("outputs.2    cancelled"), std::string::npos) << r.output;
  EXPECT_NE(before.find("comp.0       not run"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("rivulet farm: rerunning outputs task(s) 2"), std::string::npos)
      << r.output;
  const std::string after = r.output.substr(r.output.find("--- status after the resume"));
  EXPECT_NE(after.find("outputs      48     48      0       0       0"), std::string::npos)
      << r.output;
  EXPECT_NE(after.find("review       48     48      0       0       0"), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("identical: aov: 48 files"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("identical: vdb: 48 files"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("identical: comp: 48 files"), std::string::npos) << r.output;
  // A killed task leaves no half-written frame under a frame's name (the compare read every
  // file), and its rerun removed the temporary files the kill left.
  EXPECT_EQ(run_shell("find render job -name '*rivulet-tmp*' | grep .", dir.path()).status, 1);
}

}  // namespace
}  // namespace rivulet::test
