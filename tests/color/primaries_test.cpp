// Tests of the chromaticities check: published primaries against the project config's spaces.
#include "rivulet/color/primaries.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "color_test_support.h"

namespace rivulet::color {
namespace {

using testing::project_colors;

// Published primaries (ITU-R BT.709, SMPTE ST 2065-1, ACES S-2014-004, ARRI).
const Chromaticities kRec709{{0.64, 0.33}, {0.30, 0.60}, {0.15, 0.06}, {0.3127, 0.3290}};
const Chromaticities kAp0{{0.7347, 0.2653}, {0.0, 1.0}, {0.0001, -0.0770}, {0.32168, 0.33767}};
const Chromaticities kAp1{{0.713, 0.293}, {0.165, 0.830}, {0.128, 0.044}, {0.32168, 0.33767}};
const Chromaticities kAlexaWide{
    {0.6840, 0.3130}, {0.2210, 0.8480}, {0.0861, -0.1020}, {0.3127, 0.3290}};

TEST(Primaries, MeasuredAcesSpacesAreTheirPublishedPrimaries) {
  const auto ap0 = measured_primaries(project_colors(), "ACES2065-1");
  ASSERT_TRUE(ap0.has_value());
  EXPECT_NEAR(ap0->red[0], 0.7347, 1e-3);
  EXPECT_NEAR(ap0->green[1], 1.0, 1e-3);
  EXPECT_NEAR(ap0->blue[1], -0.0770, 1e-3);
  const auto ap1 = measured_primaries(project_colors(), "ACEScct");  // log: same primaries
  ASSERT_TRUE(ap1.has_value());
  EXPECT_NEAR(ap1->red[0], 0.713, 1e-3);
  EXPECT_NEAR(ap1->green[1], 0.830, 1e-3);
  EXPECT_NEAR(ap1->blue[0], 0.128, 1e-3);
}

TEST(Primaries, MatchingChromaticitiesAreNotWarnedAbout) {
  EXPECT_EQ(chromaticities_mismatch(project_colors(), "ACES2065-1", kAp0), std::nullopt);
  EXPECT_EQ(chromaticities_mismatch(project_colors(), "ACEScg", kAp1), std::nullopt);
  EXPECT_EQ(chromaticities_mismatch(project_colors(), "Linear Rec.709 (sRGB)", kRec709),
            std::nullopt);
  EXPECT_EQ(chromaticities_mismatch(project_colors(), "sRGB - Texture", kRec709), std::nullopt);
  EXPECT_EQ(chromaticities_mismatch(project_colors(), "ARRI LogC3 (EI800)", kAlexaWide),
            std::nullopt);
}

TEST(Primaries, ContradictingChromaticitiesAreWarnedAboutByName) {
  const auto warning = chromaticities_mismatch(project_colors(), "Linear Rec.709 (sRGB)", kAp0);
  ASSERT_TRUE(warning.has_value());
  EXPECT_THAT(*warning, ::testing::HasSubstr("'Linear Rec.709 (sRGB)'"));
  EXPECT_THAT(*warning, ::testing::HasSubstr("red 0.7347 0.2653"));
  EXPECT_TRUE(chromaticities_mismatch(project_colors(), "ACEScg", kAp0).has_value());
  EXPECT_TRUE(chromaticities_mismatch(project_colors(), "ACES2065-1", kRec709).has_value());
}

TEST(Primaries, DataSpacesHaveNoPrimaries) {
  EXPECT_EQ(measured_primaries(project_colors(), "Raw"), std::nullopt);
  EXPECT_EQ(chromaticities_mismatch(project_colors(), "Raw", kRec709), std::nullopt);
}

TEST(Primaries, AdaptingToTheOwnWhiteChangesNothing) {
  const auto same = adapted_to_aces_white(kAp0);
  EXPECT_NEAR(same.red[0], kAp0.red[0], 1e-9);
  EXPECT_NEAR(same.blue[1], kAp0.blue[1], 1e-9);
}

TEST(Primaries, NativeChromaticitiesHaveTheSpacesOwnWhite) {
  const auto expect_near = [](const Chromaticities& got, const Chromaticities& want, double tol) {
    EXPECT_NEAR(got.red[0], want.red[0], tol);
    EXPECT_NEAR(got.red[1], want.red[1], tol);
    EXPECT_NEAR(got.green[0], want.green[0], tol);
    EXPECT_NEAR(got.green[1], want.green[1], tol);
    EXPECT_NEAR(got.blue[0], want.blue[0], tol);
    EXPECT_NEAR(got.blue[1], want.blue[1], tol);
    EXPECT_DOUBLE_EQ(got.white[0], want.white[0]);
    EXPECT_DOUBLE_EQ(got.white[1], want.white[1]);
  };
  const auto ap1 = native_chromaticities(project_colors(), "ACEScg");
  ASSERT_TRUE(ap1.has_value());
  expect_near(*ap1, kAp1, 1e-9);
  const auto rec709 = native_chromaticities(project_colors(), "Linear Rec.709 (sRGB)");
  ASSERT_TRUE(rec709.has_value());
  expect_near(*rec709, kRec709, 2e-3);
  const auto alexa = native_chromaticities(project_colors(), "ARRI LogC3 (EI800)");
  ASSERT_TRUE(alexa.has_value());
  expect_near(*alexa, kAlexaWide, 5e-3);  // the config's ALEXA matrix, measured: green y 0.8514
  EXPECT_FALSE(native_chromaticities(project_colors(), "Raw").has_value());
}

}  // namespace
}  // namespace rivulet::color
