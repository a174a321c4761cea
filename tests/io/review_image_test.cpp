// Tests of review images: display-window cut, burn-in placement, atomic PNG/DPX output read back
// with OIIO, and resizing.
#include "rivulet/io/review_image.h"

#include <filesystem>

#include <OpenImageIO/imageio.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "error_text.h"
#include "plate_test_support.h"
#include "rivulet/core/error.h"

namespace rivulet::io {
namespace {

RgbaImage constant(int w, int h, float v) {
  RgbaImage image;
  image.width = w;
  image.height = h;
  image.rgba.assign(std::size_t(w) * h * 4, v);
  return image;
}

TEST(ReviewImage, DisplayWindowCutKeepsTheFormat) {
  Plate plate;
  plate.data_window = {-1, -1, 2, 1};
  plate.display_window = {0, 0, 3, 2};
  plate.rgba.resize(4 * 3 * 4);
  for (int y = -1; y <= 1; ++y)
    for (int x = -1; x <= 2; ++x)
      for (int c = 0; c < 4; ++c) plate.pixel(x, y)[c] = float(10 * x + y);
  const RgbaImage image = display_window_image(plate);
  EXPECT_EQ(image.width, 4);
  EXPECT_EQ(image.height, 3);
  EXPECT_EQ(image.pixel(0, 0)[0], 0.0f);   // (0, 0) of the plate
  EXPECT_EQ(image.pixel(2, 1)[0], 21.0f);  // (2, 1)
  EXPECT_EQ(image.pixel(3, 1)[0], 0.0f);   // outside the data window: black
  EXPECT_EQ(image.pixel(3, 2)[3], 0.0f);   // and transparent
}

TEST(ReviewImage, BurnInDrawsInTheChosenCorner) {
  if (burn_in_font().empty()) GTEST_SKIP() << "no DejaVu font (fonts-dejavu-core)";
  auto bright_in = [](const RgbaImage& img, int x0, int y0, int x1, int y1) {
    int n = 0;
    for (int y = y0; y < y1; ++y)
      for (int x = x0; x < x1; ++x) n += img.pixel(x, y)[0] > 0.5f;
    return n;
  };
  RgbaImage bottom = constant(280, 140, 0.0f);
  burn_in(bottom, {"frame 1001"});
  EXPECT_GT(bright_in(bottom, 0, 70, 140, 140), 20);
  EXPECT_EQ(bright_in(bottom, 140, 0, 280, 70), 0);
  RgbaImage top = constant(280, 140, 0.0f);
  burn_in(top, {"1001"}, TextCorner::TopLeft);
  EXPECT_GT(bright_in(top, 0, 0, 140, 70), 20);
  EXPECT_EQ(bright_in(top, 0, 70, 280, 140), 0);
}

TEST(ReviewImage, WritesPngAndDpxAtomicallyWithTheirDepths) {
  const auto dir = testing::temp_folder("review_write");
  RgbaImage image = constant(6, 4, 0.0f);
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 6; ++x)
      for (int c = 0; c < 3; ++c) image.pixel(x, y)[c] = testing::test_value(c, x, y) * 4;
  ReviewImageOptions options;
  options.bits = 16;
  write_review_image(dir + "/a.png", image, options);
  write_review_image(dir + "/a.dpx", image, {});
  for (const char* name : {"/a.png", "/a.dpx"}) {
    auto in = OIIO::ImageInput::open(dir + name);
    ASSERT_TRUE(in) << name;
    EXPECT_EQ(in->spec().nchannels, 3);
    std::vector<float> back(6 * 4 * 3);
    ASSERT_TRUE(in->read_image(0, 0, 0, 3, OIIO::TypeFloat, back.data()));
    const double step = std::string(name) == "/a.dpx" ? 1.0 / 1023 : 1.0 / 65535;
    if (std::string(name) == "/a.dpx") {
      EXPECT_EQ(in->spec().get_int_attribute("oiio:BitsPerSample"), 10);
    }
    EXPECT_NEAR(back[(3 * 6 + 5) * 3 + 1], image.pixel(5, 3)[1], step);
  }
  int files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) files += bool(e.is_regular_file());
  EXPECT_EQ(files, 2);  // no temporaries left
  EXPECT_THROW(write_review_image(dir + "/a.exr", image, {}), UsageError);
}

TEST(ReviewImage, BitsAFormatCannotHoldAreRefusedNotChanged) {
  EXPECT_EQ(test::error_text<UsageError>([] { check_review_bits("r.0001.jpg", 16); }),
            "--bits 16: JPEG 'r.0001.jpg' holds 8 bits per channel only");
  EXPECT_EQ(test::error_text<UsageError>([] { check_review_bits("r.0001.png", 10); }),
            "--bits 10: PNG 'r.0001.png' holds 8 or 16 bits per channel");
  EXPECT_EQ(test::error_text<UsageError>([] { check_review_bits("r.0001.tif", 12); }),
            "--bits 12: TIFF 'r.0001.tif' holds 8 or 16 bits per channel");
  for (const auto& [path, bits] : std::vector<std::pair<std::string, int>>{
           {"a.jpg", 8}, {"a.png", 16}, {"a.dpx", 10}, {"a.tiff", 16}, {"a.jpg", 0}}) {
    EXPECT_EQ(test::error_text<UsageError>([&] { check_review_bits(path, bits); }), "no error");
  }
}

// A 70 kB command line (a long --shot) in a JPEG comment made libjpeg end the process.
TEST(ReviewImage, ALongDescriptionIsCutToFitAJpegComment) {
  const auto dir = testing::temp_folder("review_description");
  ReviewImageOptions options;
  options.description = "rivulet review --shot " + std::string(70000, 'x');
  write_review_image(dir + "/a.jpg", constant(6, 4, 0.5f), options);
  auto in = OIIO::ImageInput::open(dir + "/a.jpg");
  ASSERT_TRUE(in);
  const std::string back = in->spec().get_string_attribute("ImageDescription");
  EXPECT_EQ(back.size(), 16384u + std::string("…").size());
  EXPECT_EQ(back.rfind("rivulet review --shot xxx", 0), 0u);
}

TEST(ReviewImage, ResizedKeepsAspectAndLevel) {
  const RgbaImage small = resized(constant(100, 50, 0.25f), 20);
  EXPECT_EQ(small.width, 20);
  EXPECT_EQ(small.height, 10);
  EXPECT_NEAR(small.pixel(10, 5)[0], 0.25f, 1e-6);
}

}  // namespace
}  // namespace rivulet::io
