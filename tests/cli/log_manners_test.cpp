// Farm-log manners of every command (docs/cli.md "Logs, exit status and --json"): off a terminal
// one line per frame with the command, frame, seconds and output path; the preroll said before
// the first frame; -v adds detail; exit status 2 for usage errors and 1 for runtime errors; a
// typo'd option named as unknown; the --json summary with status, version and arguments, also on
// failure; the command line in metadata shell-quoted, so that Python's shlex gives back the argv.
#include <filesystem>
#include <regex>
#include <string>

#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "shell_run.h"

namespace rivulet::test {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;
namespace fs = std::filesystem;

// A small still pane with a few drops; its time starts at `start_frame`.
std::string config(int start_frame) {
  return fmt::format(
      "seed: 3\ntime: {{ fps: 24, substeps: 2, start_frame: {} }}\n"
      "pane: {{ width_m: 0.16, height_m: 0.09 }}\n"
      "rain: {{ rate_mm_h: 20, start: scatter, start_count: 30 }}\n",
      start_frame);
}

std::string write_config(int start_frame) {
  return fmt::format("cat > c.yaml <<'EOF'\n{}EOF\n", config(start_frame));
}

int count_matches(const std::string& text, const std::regex& re) {
  return static_cast<int>(
      std::distance(std::sregex_iterator(text.begin(), text.end(), re), std::sregex_iterator()));
}

nlohmann::json read_json(const fs::path& path) {
  return nlohmann::json::parse(read_text(path), nullptr, false);
}

TEST(LogManners, SimSaysItsPrerollThenOneLinePerFrame) {
  TempDir dir("log-preroll");
  const ShellResult r = run_shell(write_config(1) +
                                      "rivulet sim --config c.yaml --frames 11-12 --aov o.####.exr "
                                      "--resolution 64x36",
                                  dir.path());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("rivulet sim: preroll 1-10 (10 frames"));
  const std::regex frame_line(R"(rivulet sim: frame (\d+) \((\d)/2\) [0-9]+\.[0-9]{2} s (\S+)\n)");
  EXPECT_EQ(count_matches(r.output, frame_line), 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("frame 11 (1/2) "));
  EXPECT_THAT(r.output, HasSubstr(" s o.0012.exr\n"));
  EXPECT_LT(r.output.find("preroll"), r.output.find("frame 11 (1/2)"));
}

TEST(LogManners, AConfigStartsAt1001AndResumesThere) {
  TempDir dir("log-1001");
  const ShellResult r =
      run_shell(write_config(1001) +
                    "rivulet sim --config c.yaml --frames 1001-1004 --points all.####.csv\n"
                    "rivulet sim --config c.yaml --frames 1001-1002 --checkpoint s.####.ckpt\n"
                    "rivulet sim --config c.yaml --frames 1003-1004 --resume s.1002.ckpt "
                    "--points part.####.csv\n",
                dir.path());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_THAT(r.output, Not(HasSubstr("preroll")));
  EXPECT_THAT(r.output, HasSubstr("rivulet sim: frame 1001 (1/4) "));
  EXPECT_THAT(r.output, HasSubstr("rivulet sim: frame 1003 (1/2) "));
  const std::string straight = read_text(dir.path() / "all.1004.csv");
  EXPECT_GT(straight.size(), 60u);  // header and drops
  EXPECT_EQ(read_text(dir.path() / "part.1004.csv"), straight);
  const ShellResult before = run_shell("rivulet sim --config c.yaml --frames 1000", dir.path());
  EXPECT_EQ(before.status, 1) << before.output;
  EXPECT_THAT(before.output, HasSubstr("before time.start_frame = 1001"));
}

TEST(LogManners, VerboseAddsDetailToEveryFrame) {
  TempDir dir("log-verbose");
  const std::string sim = "rivulet sim --config c.yaml --frames 1-2";
  const ShellResult quiet_detail = run_shell(write_config(1) + sim, dir.path());
  const ShellResult loud = run_shell(sim + " -v", dir.path());
  ASSERT_EQ(loud.status, 0) << loud.output;
  EXPECT_THAT(quiet_detail.output, Not(HasSubstr(" drops (")));
  EXPECT_EQ(
      count_matches(loud.output, std::regex(R"(rivulet sim: frame \d: \d+ drops \(\d+ moving\))")),
      2)
      << loud.output;
  EXPECT_THAT(loud.output, HasSubstr("rivulet sim: config loaded"));
}

TEST(LogManners, UsageErrorsExit2AndRuntimeErrors1) {
  TempDir dir("log-exit");
  const ShellResult missing =
      run_shell(write_config(1) + "rivulet sim --config c.yaml", dir.path());
  EXPECT_EQ(missing.status, 2) << missing.output;
  EXPECT_THAT(missing.output, HasSubstr("--frames is required"));
  const ShellResult zero =
      run_shell("rivulet sim --config c.yaml --frames 1 --checkpoint-every 0", dir.path());
  EXPECT_EQ(zero.status, 2) << zero.output;
  const ShellResult absent = run_shell("rivulet sim --config absent.yaml --frames 1", dir.path());
  EXPECT_EQ(absent.status, 1) << absent.output;
  EXPECT_THAT(absent.output, HasSubstr("absent.yaml"));
}

TEST(LogManners, ATypoedOptionIsUnknownNotAMissingRequiredOne) {
  TempDir dir("log-typo");
  const ShellResult r =
      run_shell(write_config(1) + "rivulet sim --config c.yaml --frmes 1-2", dir.path());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_THAT(
      r.output,
      HasSubstr("rivulet ERROR: unknown option '--frmes' for 'sim'; did you mean '--frames'?"));
}

TEST(LogManners, JsonSummaryOnSuccessAndOnFailure) {
  TempDir dir("log-json");
  const ShellResult ok = run_shell(
      write_config(1) + "rivulet sim --config c.yaml --frames 1 --json ok.json -q", dir.path());
  ASSERT_EQ(ok.status, 0) << ok.output;
  const nlohmann::json good = read_json(dir.path() / "ok.json");
  EXPECT_EQ(good.value("status", ""), "ok");
  EXPECT_EQ(good.value("command", ""), "sim");
  EXPECT_FALSE(good.value("version", "").empty());
  EXPECT_EQ(good["arguments"], nlohmann::json({"rivulet", "sim", "--config", "c.yaml", "--frames",
                                               "1", "--json", "ok.json", "-q"}));

  const ShellResult bad =
      run_shell("rivulet sim --config absent.yaml --frames 1 --json bad.json", dir.path());
  EXPECT_EQ(bad.status, 1) << bad.output;
  const nlohmann::json failed = read_json(dir.path() / "bad.json");
  EXPECT_EQ(failed.value("status", ""), "error");
  EXPECT_EQ(failed.value("exit_status", 0), 1);
  EXPECT_THAT(failed.value("error", ""), HasSubstr("absent.yaml"));
  EXPECT_EQ(failed["arguments"].size(), 8u);

  const ShellResult usage = run_shell("rivulet sim --config c.yaml --json u.json", dir.path());
  EXPECT_EQ(usage.status, 2) << usage.output;
  EXPECT_EQ(read_json(dir.path() / "u.json").value("exit_status", 0), 2);

  // A command that wrote its summary and then failed keeps it, marked as failed.
  const ShellResult info = run_shell("rivulet info --json i.json absent.exr", dir.path());
  EXPECT_EQ(info.status, 1) << info.output;
  const nlohmann::json info_summary = read_json(dir.path() / "i.json");
  EXPECT_EQ(info_summary.value("status", ""), "error");
  EXPECT_EQ(info_summary.value("command", ""), "info");
  EXPECT_EQ(info_summary.value("failed", 0), 1);

  // A failure never writes its summary over a file that is not one (here the config itself).
  const std::string before = read_text(dir.path() / "c.yaml");
  const ShellResult onto =
      run_shell("rivulet sim --config c.yaml --frames 1 --json c.yaml", dir.path());
  EXPECT_NE(onto.status, 0) << onto.output;
  EXPECT_EQ(read_text(dir.path() / "c.yaml"), before);
}

// The command line in the AOV header and in a review JPEG's ImageDescription reads back through
// Python's shlex as the argv that was run (spaces, parentheses and quotes included).
TEST(LogManners, CommandLineInMetadataIsShellQuoted) {
  TempDir dir("log-quote");
  const ShellResult r = run_shell(
      write_config(1) +
          "mkdir -p 'my shots'\n"
          "rivulet sim --config c.yaml --frames 1 --aov 'my shots/a.####.exr' --resolution 64x36 "
          "--set \"rain.rate_mm_h=5\" -q\n"
          "oiiotool --pattern constant:color=0.18,0.18,0.18 64x36 3 -d half -o p.0001.exr\n"
          "rivulet review --in p.####.exr --in-colorspace 'ARRI LogC3 (EI800)' "
          "--display 'sRGB - Display' --view 'ACES 1.0 - SDR Video' --out \"it's.####.jpg\"\n"
          "/usr/bin/python3 - <<'EOF'\n"
          "import shlex, OpenImageIO as oiio\n"
          "aov = oiio.ImageInput.open('my shots/a.0001.exr').spec()\n"
          "print(shlex.split(aov.getattribute('rivulet/commandLine')) == ['rivulet', 'sim', "
          "'--config', 'c.yaml', '--frames', '1', '--aov', 'my shots/a.####.exr', '--resolution', "
          "'64x36', '--set', 'rain.rate_mm_h=5', '-q'])\n"
          "jpg = oiio.ImageInput.open(\"it's.0001.jpg\").spec()\n"
          "print(shlex.split(jpg.getattribute('ImageDescription')) == ['rivulet', 'review', "
          "'--in', 'p.####.exr', '--in-colorspace', 'ARRI LogC3 (EI800)', '--display', "
          "'sRGB - Display', '--view', 'ACES 1.0 - SDR Video', '--out', \"it's.####.jpg\"])\n"
          "EOF\n",
      dir.path());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("True\nTrue\n"));
  EXPECT_THAT(r.output, Not(HasSubstr("False")));
  EXPECT_THAT(r.output, HasSubstr("rivulet review: frame 1 (1/1) "));
  EXPECT_THAT(r.output, HasSubstr(" s it's.0001.jpg\n"));
}

// comp's lines name its outputs too.
TEST(LogManners, CompWritesOneLinePerFrame) {
  TempDir dir("log-comp");
  const ShellResult r = run_shell(
      write_config(1) +
          "rivulet sim --config c.yaml --frames 1-2 --aov a.####.exr --resolution 64x36 -q\n"
          "oiiotool --pattern constant:color=0.18,0.18,0.18 64x36 3 -d half -o p.0001.exr\n"
          "cp p.0001.exr p.0002.exr\n"
          "rivulet comp --plate p.####.exr --plate-colorspace ACEScg --aov a.####.exr "
          "--out w.####.exr\n",
      dir.path());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(
      count_matches(r.output,
                    std::regex(R"(rivulet comp: frame \d \(\d/2\) [0-9.]+ s w\.000\d\.exr\n)")),
      2)
      << r.output;
}

}  // namespace
}  // namespace rivulet::test
