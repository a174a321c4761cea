// Tests of the demo's procedural street plate: determinism, HDR lights, drift, and the EXR it
// writes as OpenImageIO reads it back.
#include "cli/demo/street_plate.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>

#include <Imath/half.h>
#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include "rivulet/color/primaries.h"
#include "rivulet/core/error.h"

namespace rivulet::cli {
namespace {

StreetPlateSpec small_spec() {
  StreetPlateSpec spec;
  spec.width = 320;
  spec.height = 180;
  spec.seed = 11;
  return spec;
}

TEST(StreetPlate, SameSeedAndFrameGiveIdenticalPixels) {
  const StreetPlate a(small_spec());
  const StreetPlate b(small_spec());
  EXPECT_EQ(a.render(5).rgb, b.render(5).rgb);
}

TEST(StreetPlate, DifferentSeedsGiveDifferentStreets) {
  StreetPlateSpec other = small_spec();
  other.seed = 12;
  const PlateImage a = StreetPlate(small_spec()).render(1);
  const PlateImage b = StreetPlate(other).render(1);
  std::size_t differing = 0;
  for (std::size_t k = 0; k < a.rgb.size(); ++k) differing += a.rgb[k] != b.rgb[k];
  EXPECT_GT(differing, a.rgb.size() / 4);
}

TEST(StreetPlate, IsFiniteNonNegativeAndHdr) {
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    StreetPlateSpec spec;
    spec.seed = seed;
    const PlateImage img = StreetPlate(spec).render(1);
    ASSERT_EQ(img.rgb.size(), 1280u * 720u * 3u);
    float lo = 1e30f, hi = -1e30f;
    for (float x : img.rgb) {
      ASSERT_TRUE(std::isfinite(x));
      lo = std::min(lo, x);
      hi = std::max(hi, x);
    }
    EXPECT_GE(lo, 0.0f) << "seed " << seed;
    EXPECT_GT(hi, 4.0f) << "seed " << seed << ": the brightest lights must need HDR";
    EXPECT_LT(hi, 30.0f) << "seed " << seed;
  }
}

TEST(StreetPlate, MostOfThePictureIsNightDark) {
  const PlateImage img = StreetPlate(StreetPlateSpec{}).render(1);
  std::size_t dark = 0;
  for (std::size_t k = 1; k < img.rgb.size(); k += 3) dark += img.rgb[k] < 0.05f;
  EXPECT_GT(dark, img.rgb.size() / 3 / 3) << "at least a third of the pixels are night";
}

TEST(StreetPlate, LightsAreWarmAndColdAndTheirDiscsAppearWhereTheyAre) {
  const StreetPlateSpec spec = small_spec();
  const StreetPlate plate(spec);
  const double frame_u = static_cast<double>(spec.width) / spec.height;
  const std::vector<BokehLight> lights = plate.lights_between(0.0, frame_u);
  int warm = 0, cold = 0;
  for (const BokehLight& l : lights) {
    if (l.rgb[0] > 1.0f && l.rgb[0] > 2 * l.rgb[2]) ++warm;
    if (l.rgb[2] > 1.0f && l.rgb[2] > l.rgb[0]) ++cold;
  }
  EXPECT_GT(warm, 0);
  EXPECT_GT(cold, 0);
  // At the centre of a disc inside the frame, the pixel holds at least the disc's own radiance
  // times the flat part of its profile (0.85), on top of the background.
  const PlateImage img = plate.render(spec.first_frame);
  int checked = 0;
  for (const BokehLight& l : lights) {
    const int i = static_cast<int>(l.u * spec.height);
    const int j = static_cast<int>(l.v * spec.height);
    if (i < 0 || j < 0 || i >= spec.width || j >= spec.height || l.radius * spec.height < 4) {
      continue;
    }
    for (int c = 0; c < 3; ++c) EXPECT_GE(img.pixel(i, j)[c], 0.8f * l.rgb[c]);
    ++checked;
  }
  EXPECT_GT(checked, 3);
}

TEST(StreetPlate, LightsListDoesNotDependOnTheRangeAsked) {
  const StreetPlate plate(small_spec());
  const std::vector<BokehLight> narrow = plate.lights_between(0.5, 0.6);
  const std::vector<BokehLight> wide = plate.lights_between(-1.0, 2.0);
  ASSERT_FALSE(narrow.empty());
  const auto same = [](const BokehLight& a, const BokehLight& b) {
    return a.u == b.u && a.v == b.v && a.radius == b.radius && a.rgb[0] == b.rgb[0];
  };
  const auto it = std::search(wide.begin(), wide.end(), narrow.begin(), narrow.end(), same);
  EXPECT_NE(it, wide.end()) << "the narrow list is a contiguous run of the wide one";
}

TEST(StreetPlate, CameraDriftShiftsThePictureByTheDriftPerFrame) {
  StreetPlateSpec spec = small_spec();
  spec.drift_x_px = 2.0;
  spec.drift_y_px = 1.0;
  const StreetPlate plate(spec);
  EXPECT_DOUBLE_EQ(plate.offset_x_px(spec.first_frame), 0.0);
  EXPECT_DOUBLE_EQ(plate.offset_x_px(spec.first_frame + 3), 6.0);
  EXPECT_DOUBLE_EQ(plate.offset_y_px(spec.first_frame + 3), 3.0);
  const PlateImage f1 = plate.render(1);
  const PlateImage f2 = plate.render(2);
  std::size_t moved = 0;
  for (int j = 0; j + 1 < spec.height; ++j) {
    for (int i = 0; i + 2 < spec.width; ++i) {
      for (int c = 0; c < 3; ++c) {
        ASSERT_EQ(f2.pixel(i, j)[c], f1.pixel(i + 2, j + 1)[c]) << i << "," << j;
        moved += f2.pixel(i, j)[c] != f1.pixel(i, j)[c];
      }
    }
  }
  EXPECT_GT(moved, f1.rgb.size() / 20) << "the drift visibly changes the frame";
}

TEST(StreetPlate, RefusesAbsurdSizes) {
  StreetPlateSpec spec;
  spec.width = 0;
  EXPECT_THROW(StreetPlate{spec}, ValueError);
  spec.width = 100000;
  EXPECT_THROW(StreetPlate{spec}, ValueError);
}

TEST(StreetPlate, RecordedPrimariesAreThoseOfAcesCgInTheProjectConfig) {
  const auto colors =
      color::ColorSystem::load_file(std::string(RIVULET_SOURCE_DIR) + "/config/ocio/config.ocio");
  const float* xy = kStreetPlateChromaticities;
  const color::Chromaticities declared{
      {xy[0], xy[1]}, {xy[2], xy[3]}, {xy[4], xy[5]}, {xy[6], xy[7]}};
  const auto mismatch = color::chromaticities_mismatch(colors, kStreetPlateColorspace, declared);
  EXPECT_FALSE(mismatch.has_value()) << *mismatch;
  // The check can fail: the same primaries contradict Rec.709.
  EXPECT_TRUE(color::chromaticities_mismatch(colors, "Linear Rec.709 (sRGB)", declared));
}

class StreetPlateExr : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("rivulet-plate-test-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::filesystem::path dir_;
};

TEST_F(StreetPlateExr, OpenImageIoReadsTheValuesAndTheColourSpace) {
  const PlateImage img = StreetPlate(small_spec()).render(7);
  const std::string path = (dir_ / "street.0007.exr").string();
  write_plate_exr(path, img, 7);
  auto in = OIIO::ImageInput::open(path);
  ASSERT_TRUE(in) << OIIO::geterror();
  const OIIO::ImageSpec& spec = in->spec();
  EXPECT_EQ(spec.width, 320);
  EXPECT_EQ(spec.height, 180);
  ASSERT_EQ(spec.nchannels, 3);
  EXPECT_EQ(spec.channelnames[0], "R");
  EXPECT_EQ(spec.channelnames[2], "B");
  EXPECT_EQ(spec.format, OIIO::TypeDesc::HALF);
  EXPECT_EQ(spec.get_string_attribute("oiio:ColorSpace"), "ACEScg");
  EXPECT_EQ(spec.get_string_attribute("compression"), "zip");
  EXPECT_EQ(spec.get_int_attribute("rivulet/frame"), 7);
  const OIIO::ParamValue* chroma = spec.find_attribute("chromaticities");
  ASSERT_NE(chroma, nullptr);
  ASSERT_EQ(chroma->type().numelements(), 8);
  const float* xy = static_cast<const float*>(chroma->data());
  EXPECT_FLOAT_EQ(xy[0], 0.713f);    // AP1 red x
  EXPECT_FLOAT_EQ(xy[7], 0.33767f);  // ACES white y
  std::vector<float> pixels(img.rgb.size());
  ASSERT_TRUE(in->read_image(0, 0, 0, 3, OIIO::TypeDesc::FLOAT, pixels.data()));
  for (std::size_t k = 0; k < pixels.size(); ++k) {
    ASSERT_EQ(pixels[k], static_cast<float>(Imath::half(img.rgb[k]))) << k;
  }
}

TEST_F(StreetPlateExr, UnwritableFolderIsAnIoErrorNamingThePath) {
  const PlateImage img = StreetPlate(small_spec()).render(1);
  const std::string path = (dir_ / "missing" / "street.0001.exr").string();
  try {
    write_plate_exr(path, img, 1);
    FAIL() << "expected IoError";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("missing"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(std::filesystem::exists(path));
}

}  // namespace
}  // namespace rivulet::cli
