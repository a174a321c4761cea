// Colour conversion of premultiplied images: a log transform applied to premultiplied values
// would be wrong, so RGB is divided by alpha first and multiplied again after. Grey 0.18 ACEScg
// through ARRI LogC3 (EI800) is c·log10(a·0.18 + b) + d (ARRI's formula, ≈ 0.3910; DESIGN.md
// "Dependencies"); premultiplied by 0.5 it must come out at half that.
#include "rivulet/comp/premultiplied_color.h"

#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "rivulet/comp/image/pixel_boxes.h"

namespace rivulet::comp {
namespace {

const color::ColorSystem& colors() {
  static const color::ColorSystem c =
      color::ColorSystem::load_file(std::string(RIVULET_SOURCE_DIR) + "/config/ocio/config.ocio");
  return c;
}

const double kLogC = 0.247190 * std::log10(5.555556 * 0.18 + 0.052272) + 0.385537;

io::Plate grey(float alpha) {
  io::Plate img = blank_image({0, 0, 1, 0}, {0, 0, 1, 0});
  for (int x = 0; x < 2; ++x) {
    float* p = img.pixel(x, 0);
    p[0] = p[1] = p[2] = 0.18f * alpha;
    p[3] = alpha;
  }
  return img;
}

TEST(PremultipliedColor, RgbIsConvertedUnpremultipliedThenPremultipliedAgain) {
  io::Plate img = grey(0.5f);
  convert_premultiplied(img, true, colors(), "ACEScg", ColorTarget{"ARRI LogC3 (EI800)", "", ""});
  EXPECT_NEAR(img.pixel(1, 0)[0], 0.5 * kLogC, 2e-4);
  EXPECT_NEAR(img.pixel(1, 0)[2], 0.5 * kLogC, 2e-4);
  EXPECT_EQ(img.pixel(1, 0)[3], 0.5f);
}

TEST(PremultipliedColor, StraightAlphaIsConvertedAsItIs) {
  io::Plate img = grey(0.5f);  // RGB 0.09 read as straight colour
  convert_premultiplied(img, false, colors(), "ACEScg", ColorTarget{"ARRI LogC3 (EI800)", "", ""});
  const double expected = 0.247190 * std::log10(5.555556 * 0.09 + 0.052272) + 0.385537;
  EXPECT_NEAR(img.pixel(0, 0)[0], expected, 2e-4);
}

TEST(PremultipliedColor, ZeroAlphaKeepsItsRgbAndTheSameSpaceIsBitExact) {
  io::Plate img = grey(1.0f);
  img.pixel(0, 0)[3] = 0;  // emission with no coverage: converted as straight RGB
  convert_premultiplied(img, true, colors(), "ACEScg", ColorTarget{"ARRI LogC3 (EI800)", "", ""});
  EXPECT_NEAR(img.pixel(0, 0)[0], kLogC, 2e-4);
  io::Plate same = grey(0.3f);
  const std::vector<float> before = same.rgba;
  convert_premultiplied(same, true, colors(), "ACEScg", ColorTarget{"ACEScg", "", ""});
  EXPECT_EQ(same.rgba, before);
}

TEST(PremultipliedColor, NoNaNOrInfComeOutOfAConversion) {
  // Linear ACEScg values read as ARRI LogC3 (EI800): its inverse is (10^((x - d) / c) - b) / a,
  // which overflows a float past x ~ 9.8 (10^38.5), and Inf through the matrix to ACEScg gives
  // NaN where channels mix. Every value must come out finite, and the replacements counted.
  io::Plate img = blank_image({0, 0, 3, 0}, {0, 0, 3, 0});
  const float values[4] = {0.18f, 5.0f, 100.0f, 1000.0f};
  for (int x = 0; x < 4; ++x) {
    float* p = img.pixel(x, 0);
    p[0] = values[x];
    p[1] = values[x] * 0.5f;
    p[2] = 0.1f;
    p[3] = x == 3 ? 0.5f : 1.0f;
  }
  const long replaced = convert_premultiplied(img, true, colors(), "ARRI LogC3 (EI800)",
                                              ColorTarget{"ACEScg", "", ""});
  EXPECT_GE(replaced, 3);
  for (float v : img.rgba) EXPECT_TRUE(std::isfinite(v)) << v;
  // A finite conversion is untouched and counts nothing: 0.18 LogC3 code value is finite.
  EXPECT_GT(img.pixel(0, 0)[0], 0.0f);
  EXPECT_LT(img.pixel(0, 0)[0], 0.1f);
  io::Plate ok = grey(1.0f);
  EXPECT_EQ(convert_premultiplied(ok, true, colors(), "ACEScg",
                                  ColorTarget{"ARRI LogC3 (EI800)", "", ""}),
            0);
}

}  // namespace
}  // namespace rivulet::comp
