// Tests of ColorSystem against values worked out independently: ACES matrices, the sRGB and
// ARRI LogC3 formulas, and oiiotool --ociodisplay on the same config.
#include "rivulet/color/color_system.h"

#include <array>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "color_test_support.h"
#include "rivulet/core/error.h"

namespace rivulet::color {
namespace {

using ::testing::HasSubstr;
using testing::project_colors;

const std::vector<std::string> kCameraSpaces = {
    "ARRI LogC3 (EI800)",        "S-Log3 S-Gamut3.Cine", "Log3G10 REDWideGamutRGB",
    "CanonLog3 CinemaGamut D55", "V-Log V-Gamut",        "ACEScct"};

TEST(ColorSystem, AcesCgGreyStaysGreyInAces2065) {
  const auto out = project_colors().convert_rgb({0.18f, 0.18f, 0.18f}, "ACEScg", "ACES2065-1");
  for (float v : out) EXPECT_NEAR(v, 0.18f, 1e-5f);
}

TEST(ColorSystem, AcesCgPrimaryToAp0MatchesTheAcesMatrix) {
  // AP1 -> AP0, first column of the ACES TB-2014-004 matrix.
  const auto out = project_colors().convert_rgb({1.0f, 0.0f, 0.0f}, "ACEScg", "ACES2065-1");
  EXPECT_NEAR(out[0], 0.6954522414, 1e-5);
  EXPECT_NEAR(out[1], 0.0447945634, 1e-5);
  EXPECT_NEAR(out[2], -0.0055258826, 1e-5);
}

TEST(ColorSystem, LinearRec709ToSrgbTextureFollowsTheSrgbFormula) {
  const double expected = 1.055 * std::pow(0.18, 1.0 / 2.4) - 0.055;  // 0.46135
  const auto out = project_colors().convert_rgb({0.18f, 0.18f, 0.18f}, "Linear Rec.709 (sRGB)",
                                                "sRGB - Texture");
  for (float v : out) EXPECT_NEAR(v, expected, 1e-4);
  EXPECT_NEAR(out[0], 0.4613, 1e-3);
  const auto toe = project_colors().convert_rgb({0.002f, 0.002f, 0.002f}, "Linear Rec.709 (sRGB)",
                                                "sRGB - Texture");
  EXPECT_NEAR(toe[0], 12.92 * 0.002, 1e-4);  // the linear segment below 0.0031308
}

TEST(ColorSystem, AcesCgGreyToArriLogC3FollowsTheLogCFormula) {
  // ARRI LogC3 EI800: c·log10(a·x + b) + d, a = 5.555556, b = 0.052272, c = 0.247190,
  // d = 0.385537; grey stays grey in ALEXA Wide Gamut.
  const double expected = 0.247190 * std::log10(5.555556 * 0.18 + 0.052272) + 0.385537;
  const auto out =
      project_colors().convert_rgb({0.18f, 0.18f, 0.18f}, "ACEScg", "ARRI LogC3 (EI800)");
  for (float v : out) EXPECT_NEAR(v, expected, 2e-4);
  EXPECT_NEAR(out[0], 0.3910, 5e-4);
}

TEST(ColorSystem, AcesCgToEachCameraEncodingAndBackIsIdentity) {
  const std::vector<std::array<float, 3>> values = {
      {0.18f, 0.18f, 0.18f}, {0.5f, 0.2f, 0.05f}, {0.01f, 0.02f, 0.03f}, {2.0f, 1.0f, 0.5f}};
  for (const auto& space : kCameraSpaces) {
    for (const auto& v : values) {
      const auto encoded = project_colors().convert_rgb(v, "ACEScg", space);
      EXPECT_NE(encoded[0], v[0]) << space;  // the encoding does change the value
      const auto back = project_colors().convert_rgb(encoded, space, "ACEScg");
      for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(back[c], v[c], 1e-5 * std::abs(v[c])) << space << " channel " << c;
      }
    }
  }
}

// Runs oiiotool on one constant pixel and returns the values it prints.
std::array<float, 3> oiiotool_display_view(const std::string& args) {
  const std::string cmd = "oiiotool --colorconfig '" + testing::project_config_path() +
                          "' --pattern constant:color=" + args + " --printstats 2>&1";
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(cmd.c_str(), "r"), pclose);
  if (!pipe) return {NAN, NAN, NAN};
  char line[512];
  std::array<float, 3> v{NAN, NAN, NAN};
  while (fgets(line, sizeof line, pipe.get())) {
    if (std::sscanf(line, " Stats Avg: %f %f %f", &v[0], &v[1], &v[2]) == 3) break;
  }
  return v;
}

TEST(ColorSystem, DisplayViewMatchesOiiotoolOciodisplay) {
  if (std::system("oiiotool --version > /dev/null 2>&1") != 0) GTEST_SKIP() << "no oiiotool";
  const auto grey = project_colors().display_view_rgb({0.18f, 0.18f, 0.18f}, "ACEScg",
                                                      "sRGB - Display", "ACES 1.0 - SDR Video");
  const auto want = oiiotool_display_view(
      "0.18,0.18,0.18 1x1 3 --ociodisplay:from=ACEScg 'sRGB - Display' 'ACES 1.0 - SDR Video'");
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(grey[c], want[c], 1e-5);
  EXPECT_NEAR(grey[0], 0.356, 2e-3);  // DESIGN.md "Dependencies"

  const auto colour = project_colors().display_view_rgb(
      {0.5f, 0.18f, 0.02f}, "ACEScg", "Rec.1886 Rec.709 - Display", "ACES 1.0 - SDR Video");
  const auto want_colour = oiiotool_display_view(
      "0.5,0.18,0.02 1x1 3 --ociodisplay:from=ACEScg 'Rec.1886 Rec.709 - Display' "
      "'ACES 1.0 - SDR Video'");
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(colour[c], want_colour[c], 1e-5);
}

TEST(ColorSystem, AliasesResolveToTheirColourSpaces) {
  const std::vector<std::pair<std::string, std::string>> aliases = {
      {"Sony S-Log3 S-Gamut3.Cine", "S-Log3 S-Gamut3.Cine"},
      {"RED Log3G10 REDWideGamutRGB", "Log3G10 REDWideGamutRGB"},
      {"Canon CLog3 Cinema Gamut", "CanonLog3 CinemaGamut D55"},
      {"Panasonic V-Log V-Gamut", "V-Log V-Gamut"},
      {"lin_ap1", "ACEScg"},
      {"scene_linear", "ACEScg"},
      {"compositing_log", "ACEScct"},
      {"data", "Raw"}};
  for (const auto& [alias, name] : aliases) {
    EXPECT_TRUE(project_colors().has_colorspace(alias)) << alias;
    EXPECT_EQ(project_colors().canonical_name(alias), name);
    const auto a = project_colors().convert_rgb({0.3f, 0.2f, 0.1f}, "ACEScg", alias);
    const auto b = project_colors().convert_rgb({0.3f, 0.2f, 0.1f}, "ACEScg", name);
    EXPECT_EQ(a, b) << alias;
  }
}

TEST(ColorSystem, RolesAreThoseTheIssueAsksFor) {
  EXPECT_EQ(project_colors().scene_linear(), "ACEScg");
  EXPECT_EQ(project_colors().role("compositing_log"), "ACEScct");
  EXPECT_EQ(project_colors().role("data"), "Raw");
  for (const char* r : {"color_picking", "texture_paint", "matte_paint", "default"}) {
    EXPECT_TRUE(project_colors().role(r).has_value()) << r;
  }
  EXPECT_FALSE(project_colors().role("no_such_role").has_value());
}

TEST(ColorSystem, DisplaysAndViewsAreTheStudioNames) {
  EXPECT_THAT(
      project_colors().display_names(),
      ::testing::ElementsAre("sRGB - Display", "Rec.1886 Rec.709 - Display", "P3-D65 - Display"));
  for (const auto& display : project_colors().display_names()) {
    EXPECT_THAT(project_colors().view_names(display),
                ::testing::UnorderedElementsAre("ACES 1.0 - SDR Video", "Un-tone-mapped", "Raw"));
  }
  EXPECT_EQ(project_colors().default_display(), "sRGB - Display");
}

TEST(ColorSystem, UnknownNamesAreErrorsListingTheValidNames) {
  float px[3] = {0.1f, 0.2f, 0.3f};
  try {
    project_colors().convert(px, 1, 1, 3, "ACEScgg", "ACES2065-1");
    FAIL() << "no error";
  } catch (const ColorError& e) {
    EXPECT_THAT(e.what(), HasSubstr("unknown colour space 'ACEScgg'"));
    EXPECT_THAT(e.what(), HasSubstr("'ACEScg'"));
    EXPECT_THAT(e.what(), HasSubstr("'ARRI LogC3 (EI800)'"));
  }
  EXPECT_THROW(
      {
        try {
          project_colors().display_view(px, 1, 1, 3, "ACEScg", "sRGB", "Raw");
        } catch (const ColorError& e) {
          EXPECT_THAT(e.what(), HasSubstr("unknown display 'sRGB'"));
          EXPECT_THAT(e.what(), HasSubstr("'P3-D65 - Display'"));
          throw;
        }
      },
      ColorError);
  EXPECT_THROW(
      {
        try {
          project_colors().display_view(px, 1, 1, 3, "ACEScg", "sRGB - Display", "ACES");
        } catch (const ColorError& e) {
          EXPECT_THAT(e.what(), HasSubstr("unknown view 'ACES'"));
          EXPECT_THAT(e.what(), HasSubstr("'Un-tone-mapped'"));
          throw;
        }
      },
      ColorError);
}

TEST(ColorSystem, DataSpacesAreNeverConverted) {
  std::array<float, 3> normal{0.1f, -0.7f, 0.7f};
  EXPECT_EQ(project_colors().convert_rgb(normal, "Raw", "ACEScg"), normal);
  EXPECT_EQ(project_colors().convert_rgb(normal, "ACEScg", "data"), normal);
  EXPECT_TRUE(project_colors().is_data("Raw"));
  EXPECT_FALSE(project_colors().is_data("ACEScg"));
}

TEST(ColorSystem, ImageConversionMatchesPerPixelAndLeavesAlphaAndExtraChannels) {
  // An odd-sized image, so rows split unevenly over tasks; 5 channels: RGB, alpha, a depth.
  const long w = 257, h = 131;
  const int channels = 5;
  std::vector<float> image(w * h * channels);
  for (long y = 0; y < h; ++y)
    for (long x = 0; x < w; ++x) {
      float* p = &image[(y * w + x) * channels];
      p[0] = 0.5f + 0.5f * std::sin(x / 4.0f) * std::cos(y / 8.0f);
      p[1] = 0.01f * x;
      p[2] = 0.02f * y;
      p[3] = 0.25f;
      p[4] = 1000.0f + x;
    }
  const auto original = image;
  project_colors().convert(image.data(), w, h, channels, "ACEScg", "ARRI LogC3 (EI800)");
  for (long i = 0; i < w * h; i += 97) {
    const float* p = &original[i * channels];
    const auto want =
        project_colors().convert_rgb({p[0], p[1], p[2]}, "ACEScg", "ARRI LogC3 (EI800)");
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(image[i * channels + c], want[c], 1e-6) << i;
    EXPECT_EQ(image[i * channels + 3], 0.25f);
    EXPECT_EQ(image[i * channels + 4], p[4]);
  }
  // RGBA takes OCIO's packed RGBA path; alpha must pass through there too.
  std::vector<float> rgba = {0.18f, 0.18f, 0.18f, 0.5f, 1.0f, 0.0f, 0.0f, 0.0f};
  project_colors().convert(rgba.data(), 2, 1, 4, "ACEScg", "ACES2065-1");
  EXPECT_NEAR(rgba[0], 0.18f, 1e-5f);
  EXPECT_EQ(rgba[3], 0.5f);
  EXPECT_NEAR(rgba[4], 0.6954522414f, 1e-5f);
  EXPECT_EQ(rgba[7], 0.0f);
}

TEST(ColorSystem, ProcessorsAreBuiltOnceAndShared) {
  const auto colors = ColorSystem::load_file(testing::project_config_path());
  std::vector<float> px(4 * 64 * 64, 0.18f);
  EXPECT_EQ(colors.cached_processor_count(), 0u);
  colors.convert(px.data(), 64, 64, 4, "ACEScg", "ACEScct");
  colors.convert(px.data(), 64, 64, 4, "ACEScct", "ACEScg");
  colors.convert(px.data(), 64, 64, 4, "lin_ap1", "ACEScct");  // alias: same processor
  const ColorSystem copy = colors;
  copy.display_view(px.data(), 64, 64, 4, "ACEScg", "sRGB - Display", "Raw");
  EXPECT_EQ(colors.cached_processor_count(), 3u);
}

TEST(ColorSystem, FewerThanThreeChannelsIsAnError) {
  float y[4] = {0.18f, 0.18f, 0.18f, 0.18f};
  EXPECT_THROW(project_colors().convert(y, 4, 1, 1, "ACEScg", "ACEScct"), ColorError);
}

TEST(ColorSystem, ABrokenConfigIsAColorErrorNamingTheFile) {
  const std::string path = ::testing::TempDir() + "/broken.ocio";
  FILE* f = std::fopen(path.c_str(), "w");
  ASSERT_NE(f, nullptr);
  std::fputs("ocio_profile_version: 2.1\ncolorspaces: [ nope\n", f);
  std::fclose(f);
  try {
    ColorSystem::load_file(path);
    FAIL() << "no error";
  } catch (const ColorError& e) {
    EXPECT_THAT(e.what(), HasSubstr(path));
  }
}

}  // namespace
}  // namespace rivulet::color
