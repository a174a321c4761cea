// Whole-command tests of `rivulet review`: values through the display/view checked against
// oiiotool --ociodisplay on the same config, sequences, contact sheet, movie, and the errors
// users see (unknown names, missing frames, damaged files, no ffmpeg).
#include <cstdio>
#include <filesystem>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "shell_run.h"

namespace rivulet::test {
namespace {

using ::testing::HasSubstr;

const std::string kConfig = std::string(RIVULET_SOURCE_DIR) + "/config/ocio/config.ocio";
const std::string kPlates = std::string(RIVULET_SHARED_DIR) + "/plates/openexr-images";

bool have_plates() {
  return std::filesystem::is_directory(kPlates);
}

// The first "Stats Avg:" value oiiotool prints, in 0-1 (integer images print "(of 65535)").
double avg_from(const std::string& output) {
  const auto at = output.find("Stats Avg:");
  if (at == std::string::npos) return -1;
  double v = -1;
  std::sscanf(output.c_str() + at, "Stats Avg: %lf", &v);
  const auto line_end = output.find('\n', at);
  const auto of = output.find("(of ", at);
  double full = 1;
  if (of != std::string::npos && of < line_end) std::sscanf(output.c_str() + of, "(of %lf", &full);
  return v / full;
}

const std::string kReview =
    "rivulet review --in-colorspace ACEScg --display 'sRGB - Display' --view 'ACES 1.0 - SDR "
    "Video' ";

TEST(ReviewCommand, DisplayViewMatchesOiiotoolOnTheSameConfig) {
  TempDir dir("review-value");
  const auto r = run_shell(
      "oiiotool --pattern constant:color=0.18,0.18,0.18 64x32 3 -d float -o g.exr\n" + kReview +
          "--in g.exr --out g.png --bits 16 -q\n"
          "oiiotool g.png --printstats | grep 'Stats Avg'\n"
          "echo ===\n"
          "oiiotool --colorconfig '" +
          kConfig +
          "' g.exr --ociodisplay:from=ACEScg 'sRGB - Display' 'ACES 1.0 - SDR Video' --printstats",
      dir.path());
  ASSERT_EQ(r.status, 0) << r.output;
  const auto split = r.output.find("===");
  const double ours = avg_from(r.output.substr(0, split));
  const double theirs = avg_from(r.output.substr(split));
  EXPECT_NEAR(ours, theirs, 1.5 / 65535) << r.output;
  EXPECT_NEAR(ours, 0.356, 2e-3);
}

TEST(ReviewCommand, SequenceWithFramesContactSheetAndBurnIn) {
  TempDir dir("review-seq");
  const auto r = run_shell(
      "for f in 1001 1002 1003 1004; do oiiotool --pattern fill:left=0.1,0.1,0.1:right=0.9,0.5,0.2 "
      "96x48 3 -d half -o in.$f.exr; done\nmkdir out\n" +
          kReview +
          "--in in.####.exr --frames 1002-1004 --out out/r.####.jpg --burn-in --shot sh010 "
          "--contact-sheet sheet.png --contact-columns 2 --contact-width 64 --json s.json -q\n"
          "ls out\n"
          "oiiotool --info sheet.png",
      dir.path());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("r.1002.jpg"));
  EXPECT_THAT(r.output, HasSubstr("r.1004.jpg"));
  EXPECT_THAT(r.output, ::testing::Not(HasSubstr("r.1001.jpg")));
  // 2 columns of 64 px thumbnails with 4 px gaps; 2 rows of 32 px.
  EXPECT_THAT(r.output, HasSubstr("140 x   76"));
  EXPECT_THAT(read_text(dir.path() / "s.json"), HasSubstr("\"frames\": [\n    1002,"));
}

// The burn-in (docs/color.md "Review"): white DejaVu Sans text 1/28 of the frame high (at least
// 10 px) with a 1-pixel shadow, in the bottom-left corner, the shot and frame above the display /
// view, drawn on the display-referred image. oiiotool --text drawing the same two lines there on
// the frame without burn-in gives the burned frame to 8-bit rounding (2 code values at the
// text's edges); above the text the two frames are equal.
TEST(ReviewCommand, BurnInIsTheTextAloneOverTheSameFrame) {
  if (std::system("test -f /usr/share/fonts/truetype/dejavu/DejaVuSans.ttf") != 0) {
    GTEST_SKIP() << "no DejaVu font (fonts-dejavu-core)";
  }
  TempDir dir("review-burn");
  // 256 x 128: text 10 px, baselines at 128 - 5 - 12 = 111 and 123, left margin 5.
  const std::string text = ":x=5:size=10:font=DejaVuSans:color=1,1,1,1:shadow=1";
  const auto r = run_shell(
      "oiiotool --pattern fill:left=0.05,0.1,0.2:right=0.5,0.3,0.1 256x128 3 -d half -o "
      "in.1001.exr\n" +
          kReview + "--in in.####.exr --frames 1001 --out plain.####.png -q\n" + kReview +
          "--in in.####.exr --frames 1001 --out burn.####.png --shot sh010 -q\n"
          "oiiotool plain.1001.png --text" +
          text + ":y=111 'sh010   frame 1001' --text" + text +
          ":y=123 'sRGB - Display / ACES 1.0 - SDR Video' -o text.png\n"
          "echo '== text'; oiiotool burn.1001.png text.png --fail 0.01 --warn 0.01 --diff\n"
          "echo '== above'; oiiotool burn.1001.png --cut 256x100+0+0 plain.1001.png "
          "--cut 256x100+0+0 --fail 0 --diff\n"
          "echo '== burned'; oiiotool burn.1001.png plain.1001.png --diff || true\n",
      dir.path());
  ASSERT_EQ(r.status, 0) << r.output;
  const auto text_at = r.output.find("== text"), above_at = r.output.find("== above"),
             burned_at = r.output.find("== burned");
  ASSERT_NE(burned_at, std::string::npos) << r.output;
  EXPECT_THAT(r.output.substr(text_at, above_at - text_at), HasSubstr("PASS"));
  EXPECT_THAT(r.output.substr(above_at, burned_at - above_at), HasSubstr("PASS"));
  // The burn-in changes something (a few thousand pixels of text).
  EXPECT_THAT(r.output.substr(burned_at), HasSubstr("FAILURE")) << r.output;
}

TEST(ReviewCommand, UnknownNamesListTheValidOnes) {
  TempDir dir("review-names");
  auto r = run_shell(
      "oiiotool --pattern constant:color=0.5,0.5,0.5 8x8 3 -o g.exr\n"
      "rivulet review --in g.exr --in-colorspace ACEScgg --out g.png",
      dir.path());
  EXPECT_EQ(r.status, 1);
  EXPECT_THAT(r.output, HasSubstr("unknown colour space 'ACEScgg'"));
  EXPECT_THAT(r.output, HasSubstr("'ARRI LogC3 (EI800)'"));
  r = run_shell("rivulet review --in g.exr --display 'sRGB - Display' --view Film --out g.png",
                dir.path());
  EXPECT_EQ(r.status, 1);
  EXPECT_THAT(r.output, HasSubstr("unknown view 'Film'"));
  EXPECT_THAT(r.output, HasSubstr("'ACES 1.0 - SDR Video'"));
}

TEST(ReviewCommand, MissingFramesAreErrorsUnlessHeld) {
  TempDir dir("review-missing");
  const std::string make =
      "for f in 1 2 4; do oiiotool --pattern constant:color=0.2,0.2,0.2 8x8 3 -o p.$f.exr; done\n";
  auto r = run_shell(make + kReview + "--in p.#.exr --frames 1-4 --out o.#.png", dir.path());
  EXPECT_EQ(r.status, 1);
  EXPECT_THAT(r.output, HasSubstr("plate frame 3 is missing"));
  EXPECT_THAT(r.output, HasSubstr("p.3.exr"));
  r = run_shell(kReview + "--in p.#.exr --frames 1-4 --out o.#.png --missing-frames hold && ls",
                dir.path());
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("WARNING: plate frame 3 is missing"));
  EXPECT_THAT(r.output, HasSubstr("o.3.png"));
}

TEST(ReviewCommand, DamagedInputIsOneLineNamingTheFile) {
  TempDir dir("review-damaged");
  auto r = run_shell("printf 'v/1\\001garbage' > bad.exr\n" + kReview + "--in bad.exr --out x.jpg",
                     dir.path());
  EXPECT_EQ(r.status, 1);
  EXPECT_THAT(r.output, HasSubstr("rivulet ERROR: plate 'bad.exr'"));
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "x.jpg"));
}

TEST(ReviewCommand, OutputNamingTheInputIsRefused) {
  TempDir dir("review-self");
  auto r = run_shell("oiiotool --pattern constant:color=0.5,0.5,0.5 8x8 3 -o g.png\n" + kReview +
                         "--in g.png --out ./g.png",
                     dir.path());
  EXPECT_EQ(r.status, 1);
  EXPECT_THAT(r.output, HasSubstr("would overwrite the input"));
}

TEST(ReviewCommand, MovieNeedsFfmpegAndGetsEveryFrame) {
  TempDir dir("review-movie");
  const std::string make =
      "for f in 1 2 3 4 5; do oiiotool --pattern constant:color=0.$f,0.2,0.2 32x18 3 -o p.$f.exr; "
      "done\n";
  auto r = run_shell(make + "env PATH=\"$(dirname \"$(command -v rivulet)\")\" " + kReview +
                         "--in p.#.exr --movie m.mp4",
                     dir.path());
  EXPECT_EQ(r.status, 1);
  EXPECT_THAT(r.output, HasSubstr("needs ffmpeg"));
  if (std::system("command -v ffmpeg > /dev/null && command -v ffprobe > /dev/null") != 0) {
    GTEST_SKIP() << "no ffmpeg/ffprobe";
  }
  r = run_shell(
      kReview +
          "--in p.#.exr --movie m.mp4 --fps 25 -q\n"
          "ffprobe -v error -count_frames -show_entries stream=nb_read_frames,r_frame_rate "
          "-of compact m.mp4; ls -a",
      dir.path());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("r_frame_rate=25/1"));
  EXPECT_THAT(r.output, HasSubstr("nb_read_frames=5"));
  EXPECT_THAT(r.output, ::testing::Not(HasSubstr("rivulet-frames")));  // temporaries removed
}

TEST(ReviewCommand, MovieIsTaggedWithTheChosenDisplaysTransfer) {
  if (std::system("command -v ffmpeg > /dev/null && command -v ffprobe > /dev/null") != 0) {
    GTEST_SKIP() << "no ffmpeg/ffprobe";
  }
  TempDir dir("review-movie-tags");
  const std::string make =
      "for f in 1 2; do oiiotool --pattern constant:color=0.$f,0.2,0.2 32x18 3 -o p.$f.exr; "
      "done\n";
  const std::string probe =
      "ffprobe -v error -show_entries stream=color_transfer,color_primaries -of compact m.mp4\n";
  // The default display (the config's first, sRGB) was left untagged before; P3-D65 is a 2.6
  // power law on P3 primaries (H.273: SMPTE ST 428-1 transfer, SMPTE EG 432 primaries).
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"", "color_transfer=iec61966-2-1|color_primaries=bt709"},
      {"--display 'Rec.1886 Rec.709 - Display' --view 'ACES 1.0 - SDR Video'",
       "color_transfer=bt709|color_primaries=bt709"},
      {"--display 'P3-D65 - Display' --view 'ACES 1.0 - SDR Video'",
       "color_transfer=smpte428|color_primaries=smpte432"}};
  for (const auto& [display, tags] : cases) {
    auto r =
        run_shell(make + "rivulet review --in-colorspace ACEScg --in p.#.exr --movie m.mp4 -q " +
                      display + "\n" + probe,
                  dir.path());
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_THAT(r.output, HasSubstr(tags)) << display;
  }
}

TEST(ReviewCommand, ChromaticitiesContradictingTheColourSpaceAreWarnedAbout) {
  if (!have_plates()) GTEST_SKIP() << "../shared/plates is absent";
  TempDir dir("review-chroma");
  const std::string carrots = kPlates + "/ScanLines/Carrots.exr";  // AP0 chromaticities
  auto r = run_shell(
      "rivulet review --in '" + carrots + "' --in-colorspace 'Linear Rec.709 (sRGB)' --out c.jpg",
      dir.path());
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("WARNING: plate '" + carrots));
  EXPECT_THAT(r.output, HasSubstr("contradicts colour space 'Linear Rec.709 (sRGB)'"));
  r = run_shell("rivulet review --in '" + carrots + "' --in-colorspace ACES2065-1 --out c.jpg",
                dir.path());
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_THAT(r.output, ::testing::Not(HasSubstr("WARNING")));
}

TEST(ReviewCommand, NanAndInfAreReported) {
  if (!have_plates()) GTEST_SKIP() << "../shared/plates is absent";
  TempDir dir("review-nan");
  auto r = run_shell(
      kReview + "--in '" + kPlates + "/TestImages/BrightRingsNanInf.exr' --out n.png --json n.json",
      dir.path());
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("NaN/Inf values"));
  EXPECT_THAT(read_text(dir.path() / "n.json"),
              ::testing::Not(HasSubstr("\"nonfinite_replaced\": 0")));
}

}  // namespace
}  // namespace rivulet::test
