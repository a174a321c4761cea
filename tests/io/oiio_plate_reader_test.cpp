// Tests of non-EXR plates through OIIO ImageInput: a 16-bit DPX with alpha, timecode and frame
// rate, and a grey PNG, written here with known pixels.
#include "rivulet/io/oiio_plate_reader.h"

#include <OpenEXR/ImfRationalAttribute.h>
#include <OpenEXR/ImfTimeCodeAttribute.h>
#include <OpenImageIO/imageio.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "plate_test_support.h"
#include "rivulet/core/error.h"
#include "rivulet/io/plate_reader.h"

namespace rivulet::io {
namespace {

void write_image(const std::string& path, OIIO::ImageSpec spec, const std::vector<float>& pixels) {
  auto out = OIIO::ImageOutput::create(path);
  ASSERT_TRUE(out);
  ASSERT_TRUE(out->open(path, spec));
  ASSERT_TRUE(out->write_image(OIIO::TypeFloat, pixels.data()));
  out->close();
}

TEST(OiioPlateReader, DpxWithAlphaTimecodeAndFrameRate) {
  const auto dir = testing::temp_folder("dpx");
  const int w = 9, h = 5;
  OIIO::ImageSpec spec(w, h, 4, OIIO::TypeDesc::UINT16);
  spec.alpha_channel = 3;
  const unsigned int tc[2] = {0x01020304u, 0u};  // 01:02:03:04 in SMPTE BCD
  spec.attribute("smpte:TimeCode", OIIO::TypeTimeCode, tc);
  spec.attribute("dpx:FrameRate", 25.0f);
  std::vector<float> pixels(std::size_t(w) * h * 4);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < 4; ++c)
        pixels[(std::size_t(y) * w + x) * 4 + c] = c == 3 ? 1.0f : testing::test_value(c, x, y);
  write_image(dir + "/p.dpx", spec, pixels);

  const Plate plate = read_plate(dir + "/p.dpx");
  EXPECT_EQ(plate.data_window, (PixelBox{0, 0, 8, 4}));
  EXPECT_EQ(plate.display_window, (PixelBox{0, 0, 8, 4}));
  EXPECT_TRUE(plate.has_alpha);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(plate.pixel(7, 3)[c], testing::test_value(c, 7, 3), 1e-4);
  const auto* timecode = plate.find_attribute("timeCode");
  ASSERT_NE(timecode, nullptr);
  const auto& t = dynamic_cast<const Imf::TimeCodeAttribute&>(*timecode->value).value();
  EXPECT_EQ(t.hours(), 1);
  EXPECT_EQ(t.minutes(), 2);
  EXPECT_EQ(t.seconds(), 3);
  EXPECT_EQ(t.frame(), 4);
  const auto* rate = plate.find_attribute("framesPerSecond");
  ASSERT_NE(rate, nullptr);
  EXPECT_EQ(dynamic_cast<const Imf::RationalAttribute&>(*rate->value).value().n, 25);
  EXPECT_EQ(dynamic_cast<const Imf::RationalAttribute&>(*rate->value).value().d, 1u);
}

TEST(OiioPlateReader, GreyPngSpreadsToRgb) {
  const auto dir = testing::temp_folder("png");
  OIIO::ImageSpec spec(4, 4, 1, OIIO::TypeDesc::UINT8);
  std::vector<float> pixels(16);
  for (int i = 0; i < 16; ++i) pixels[i] = i / 15.0f;
  write_image(dir + "/g.png", spec, pixels);
  const Plate plate = read_plate(dir + "/g.png");
  EXPECT_FALSE(plate.has_alpha);
  EXPECT_NEAR(plate.pixel(3, 2)[0], 11 / 15.0f, 1.0f / 255);
  EXPECT_EQ(plate.pixel(3, 2)[1], plate.pixel(3, 2)[0]);
  EXPECT_EQ(plate.pixel(3, 2)[2], plate.pixel(3, 2)[0]);
  EXPECT_EQ(plate.pixel(3, 2)[3], 1.0f);
}

TEST(OiioPlateReader, LayersAndViewsAreRefusedForNonExr) {
  const auto dir = testing::temp_folder("nonexr");
  write_image(dir + "/g.png", OIIO::ImageSpec(2, 2, 3, OIIO::TypeDesc::UINT8),
              std::vector<float>(12, 0.5f));
  PlateReadOptions options;
  options.selection.view = "left";
  EXPECT_THROW(read_plate(dir + "/g.png", options), IoError);
}

TEST(OiioPlateReader, GarbageIsRefusedNamingTheFile) {
  const auto dir = testing::temp_folder("garbage");
  {
    std::FILE* f = std::fopen((dir + "/x.dpx").c_str(), "wb");
    std::fputs("SDPX but not really a DPX file at all", f);
    std::fclose(f);
  }
  try {
    read_plate(dir + "/x.dpx");
    FAIL();
  } catch (const IoError& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("x.dpx"));
  }
}

}  // namespace
}  // namespace rivulet::io
