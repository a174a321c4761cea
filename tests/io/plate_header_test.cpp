// Tests of plate header validation: window checks with hand-made boxes, magic numbers, and an
// absurd EXR header refused with its size before anything is allocated.
#include "rivulet/io/plate_header.h"

#include <fstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "error_text.h"
#include "plate_test_support.h"
#include "rivulet/core/error.h"

namespace rivulet::io {
namespace {

using ::testing::HasSubstr;

std::string validate_message(const PixelBox& data, const PixelBox& display,
                             const PlateLimits& limits = {}) {
  return test::error_text<IoError>([&] { validate_windows(data, display, limits); });
}

TEST(PlateHeader, OrdinaryWindowsPass) {
  EXPECT_EQ(validate_message({654, 245, 1564, 1120}, {0, 0, 2047, 1555}), "no error");
  // Overscan: a data window bigger than the frame on every side, within one frame size.
  EXPECT_EQ(validate_message({-100, -50, 2147, 1605}, {0, 0, 2047, 1555}), "no error");
}

TEST(PlateHeader, AFarOutDataWindowIsRefusedWithItsSize) {
  // The damaged file oiiotool accepted: a 65623x1 data window in a 64x64 frame.
  const auto message = validate_message({0, 0, 65622, 0}, {0, 0, 63, 63});
  EXPECT_THAT(message, HasSubstr("(0 0) - (65622 0)"));
  EXPECT_THAT(message, HasSubstr("65623x1"));
  EXPECT_THAT(message, HasSubstr("64x64"));
}

TEST(PlateHeader, EmptyAndHugeWindowsAreRefused) {
  EXPECT_THAT(validate_message({0, 0, -1, 10}, {0, 0, 63, 63}), HasSubstr("data window"));
  EXPECT_THAT(validate_message({0, 0, 63, 63}, {5, 5, 4, 4}), HasSubstr("display window"));
  EXPECT_THAT(validate_message({0, 0, 99999, 9}, {0, 0, 99999, 9}),
              HasSubstr("100000x10 pixels, more than the 65536 allowed"));
  PlateLimits small;
  small.max_pixels = 1000;
  EXPECT_THAT(validate_message({0, 0, 99, 99}, {0, 0, 99, 99}, small),
              HasSubstr("100x100 = 10000 pixels, over the budget of 1000"));
}

TEST(PlateHeader, InspectReportsPartsWindowsAndChannels) {
  const auto dir = testing::temp_folder("inspect");
  Imf::Header header(Imath::Box2i({0, 0}, {19, 9}), Imath::Box2i({2, 3}, {7, 8}));
  testing::write_test_exr(dir + "/a.exr", header, {"R", "G", "B", "A", "depth.Z"});
  const auto info = inspect_exr_header(dir + "/a.exr", {});
  ASSERT_EQ(info.parts.size(), 1u);
  EXPECT_EQ(info.parts[0].display_window, (PixelBox{0, 0, 19, 9}));
  EXPECT_EQ(info.parts[0].data_window, (PixelBox{2, 3, 7, 8}));
  ASSERT_EQ(info.parts[0].channels.size(), 5u);
  EXPECT_EQ(info.parts[0].channels[0].name, "A");  // OpenEXR sorts channels by name
  EXPECT_EQ(info.parts[0].channels[4].name, "depth.Z");
  EXPECT_EQ(info.parts[0].channels[4].pixel_type, 2);
}

TEST(PlateHeader, AnAbsurdlyLargeHeaderIsRefusedBeforeDecoding) {
  const auto dir = testing::temp_folder("absurd");
  {
    // A header claiming 60000x60000 pixels; the pixels are never written.
    Imf::Header header(60000, 60000);
    header.channels().insert("R", Imf::Channel(Imf::HALF));
    Imf::OutputFile out((dir + "/big.exr").c_str(), header);
  }
  try {
    inspect_exr_header(dir + "/big.exr", {});
    FAIL() << "accepted";
  } catch (const IoError& e) {
    EXPECT_THAT(e.what(), HasSubstr("60000x60000 = 3600000000 pixels"));
  }
}

}  // namespace
}  // namespace rivulet::io
