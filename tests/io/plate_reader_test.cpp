// Tests of read_plate: the 185 damaged EXRs of OpenEXR's corpus refused with one line naming
// the file, missing files, NaN/Inf replacement counted against OpenEXR's own reading, limits.
#include "rivulet/io/plate_reader.h"

#include <cmath>
#include <filesystem>

#include <OpenEXR/ImfArray.h>
#include <OpenEXR/ImfRgbaFile.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "plate_test_support.h"
#include "rivulet/core/error.h"

namespace rivulet::io {
namespace {

using ::testing::HasSubstr;

TEST(PlateReader, EveryDamagedFileIsRefusedWithOneLineNamingIt) {
  RIVULET_REQUIRE_PLATES(plates);
  int refused = 0;
  for (const auto& entry : std::filesystem::directory_iterator(plates + "/Damaged")) {
    const std::string path = entry.path().string();
    if (entry.path().extension() == ".rst") continue;
    try {
      read_plate(path);
      ADD_FAILURE() << "accepted " << path;
    } catch (const IoError& e) {
      const std::string message = e.what();
      EXPECT_THAT(message, HasSubstr(entry.path().filename().string()));
      EXPECT_EQ(message.find('\n'), std::string::npos) << message;
      ++refused;
    }
  }
  EXPECT_EQ(refused, 185);
}

TEST(PlateReader, AMissingFileIsAnErrorNamingIt) {
  try {
    read_plate("/nonexistent/plate.0001.exr");
    FAIL();
  } catch (const IoError& e) {
    EXPECT_STREQ(e.what(), "plate '/nonexistent/plate.0001.exr': does not exist");
  }
}

TEST(PlateReader, NanAndInfAreReplacedAndCounted) {
  RIVULET_REQUIRE_PLATES(plates);
  const auto path = plates + "/TestImages/BrightRingsNanInf.exr";
  // Count with OpenEXR's RGBA interface, independently of the plate reader.
  Imf::RgbaInputFile in(path.c_str());
  const Imath::Box2i dw = in.dataWindow();
  const long w = dw.max.x - dw.min.x + 1, h = dw.max.y - dw.min.y + 1;
  Imf::Array2D<Imf::Rgba> pixels(h, w);
  in.setFrameBuffer(&pixels[0][0] - dw.min.x - dw.min.y * w, 1, w);
  in.readPixels(dw.min.y, dw.max.y);
  long nonfinite = 0;
  for (long y = 0; y < h; ++y)
    for (long x = 0; x < w; ++x) {
      const Imf::Rgba& p = pixels[y][x];
      for (half v : {p.r, p.g, p.b}) nonfinite += !v.isFinite();
      if (in.channels() & Imf::WRITE_A) nonfinite += !p.a.isFinite();
    }
  ASSERT_GT(nonfinite, 0);
  const Plate plate = read_plate(path);
  EXPECT_EQ(plate.nonfinite_replaced, nonfinite);
  for (float v : plate.rgba) ASSERT_TRUE(std::isfinite(v));
}

TEST(PlateReader, ReplaceNonfiniteUsesZeroAndTheLargestHalf) {
  std::vector<float> v = {NAN, INFINITY, -INFINITY, 1.5f};
  EXPECT_EQ(replace_nonfinite(v), 3);
  EXPECT_THAT(v, ::testing::ElementsAre(0.0f, 65504.0f, -65504.0f, 1.5f));
}

TEST(PlateReader, LimitsRefuseBeforeDecodingNamingTheSize) {
  const auto dir = testing::temp_folder("limits");
  testing::write_test_exr(dir + "/p.exr", Imf::Header(40, 30), {"R", "G", "B"});
  PlateReadOptions options;
  options.limits.max_pixels = 1000;
  try {
    read_plate(dir + "/p.exr", options);
    FAIL();
  } catch (const IoError& e) {
    EXPECT_THAT(e.what(), HasSubstr("p.exr"));
    EXPECT_THAT(e.what(), HasSubstr("40x30 = 1200 pixels, over the budget of 1000"));
  }
}

TEST(PlateReader, HeaderSummaryWithoutDecoding) {
  const auto dir = testing::temp_folder("summary");
  testing::write_test_exr(dir + "/p.exr", Imf::Header(40, 30), {"R", "G", "B", "Z"});
  const auto summary = read_plate_header(dir + "/p.exr");
  EXPECT_EQ(summary.format, "openexr");
  EXPECT_EQ(summary.display_window, (PixelBox{0, 0, 39, 29}));
  EXPECT_THAT(summary.channels, ::testing::ElementsAre("B", "G", "R", "Z"));
}

TEST(PlateReader, ADepthChannelIsReadOverTheDataWindow) {
  const auto dir = testing::temp_folder("depth");
  const Imath::Box2i display({0, 0}, {39, 29}), data({5, 4}, {24, 19});
  testing::write_test_exr(dir + "/p.exr", Imf::Header(display, data), {"R", "G", "B", "Z"});
  PlateReadOptions options;
  options.selection.depth = "Z";
  const Plate plate = read_plate(dir + "/p.exr", options);
  EXPECT_EQ(plate.data_window, (PixelBox{5, 4, 24, 19}));
  ASSERT_EQ(plate.depth.size(), 20u * 16u);
  for (const auto& [x, y] :
       {std::pair{5, 4}, std::pair{24, 4}, std::pair{13, 11}, std::pair{24, 19}}) {
    // Z is the fourth channel written: 0.04 + 0.001 x + 0.0001 y (plate_test_support.h).
    EXPECT_FLOAT_EQ(plate.depth[std::size_t(y - 4) * 20 + std::size_t(x - 5)],
                    0.04f + 0.001f * x + 0.0001f * y);
  }
  EXPECT_FLOAT_EQ(plate.pixel(13, 11)[0], testing::test_value(0, 13, 11));  // R as before
  EXPECT_TRUE(read_plate(dir + "/p.exr").depth.empty());                    // only when asked
}

TEST(PlateReader, AMissingDepthChannelIsNamedWithTheChannelsThereAre) {
  const auto dir = testing::temp_folder("no-depth");
  testing::write_test_exr(dir + "/p.exr", Imf::Header(8, 8), {"R", "G", "B"});
  PlateReadOptions options;
  options.selection.depth = "depth.Z";
  try {
    read_plate(dir + "/p.exr", options);
    FAIL();
  } catch (const IoError& e) {
    EXPECT_EQ(std::string(e.what()), "plate '" + dir +
                                         "/p.exr': has no depth channel 'depth.Z' "
                                         "(--plate-depth); it has: B, G, R");
  }
}

TEST(PlateReader, ATruncatedFileIsRefused) {
  const auto dir = testing::temp_folder("truncated");
  testing::write_test_exr(dir + "/p.exr", Imf::Header(64, 64), {"R", "G", "B"});
  std::filesystem::resize_file(dir + "/p.exr", std::filesystem::file_size(dir + "/p.exr") / 2);
  EXPECT_THROW(read_plate(dir + "/p.exr"), IoError);
}

}  // namespace
}  // namespace rivulet::io
