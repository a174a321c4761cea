// Tests of EXR plates: the Beachball stereo sequence (windows, views, layers) checked against
// OpenImageIO's own EXR reader, and made-up files with known pixels, parts, views and metadata.
#include "rivulet/io/exr_plate_reader.h"

#include <cmath>

#include <OpenEXR/ImfChromaticitiesAttribute.h>
#include <OpenEXR/ImfInputFile.h>
#include <OpenEXR/ImfMultiPartOutputFile.h>
#include <OpenEXR/ImfOutputPart.h>
#include <OpenEXR/ImfPartType.h>
#include <OpenEXR/ImfRgbaFile.h>
#include <OpenEXR/ImfStandardAttributes.h>
#include <OpenImageIO/imageio.h>
#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "plate_test_support.h"
#include "rivulet/core/error.h"
#include "rivulet/io/plate_reader.h"

namespace rivulet::io {
namespace {

using ::testing::HasSubstr;
using testing::test_value;

// Channel values of one pixel as OpenImageIO's EXR reader sees them.
std::vector<float> oiio_pixel(const std::string& path, int x, int y,
                              const std::vector<std::string>& channels) {
  auto in = OIIO::ImageInput::open(path);
  if (!in) return {};
  const OIIO::ImageSpec spec = in->spec();
  const std::size_t n = std::size_t(spec.nchannels);
  std::vector<float> pixels;
  std::size_t offset = 0;
  if (spec.tile_width > 0) {  // tiled: the whole image
    pixels.resize(std::size_t(spec.width) * spec.height * n);
    in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeFloat, pixels.data());
    offset = (std::size_t(y - spec.y) * spec.width + std::size_t(x - spec.x)) * n;
  } else {  // one scan line
    pixels.resize(std::size_t(spec.width) * n);
    in->read_scanlines(0, 0, y, y + 1, 0, 0, spec.nchannels, OIIO::TypeFloat, pixels.data());
    offset = std::size_t(x - spec.x) * n;
  }
  std::vector<float> out;
  for (const auto& name : channels) {
    const int c = spec.channelindex(name);
    out.push_back(c < 0 ? NAN : pixels[offset + std::size_t(c)]);
  }
  return out;
}

TEST(ExrPlateReader, BeachballFramesKeepWindowsAndDefaultView) {
  RIVULET_REQUIRE_PLATES(plates);
  for (int frame = 1; frame <= 8; ++frame) {
    const auto path = fmt::format("{}/Beachball/singlepart.{:04d}.exr", plates, frame);
    const Plate plate = read_plate(path);
    EXPECT_EQ(plate.display_window, (PixelBox{0, 0, 2047, 1555})) << frame;
    // The ball moves: each frame has its own data window, as OIIO reads it.
    auto in = OIIO::ImageInput::open(path);
    ASSERT_TRUE(in);
    const OIIO::ImageSpec& s = in->spec();
    EXPECT_EQ(plate.data_window, (PixelBox{s.x, s.y, s.x + s.width - 1, s.y + s.height - 1}));
    EXPECT_LT(plate.data_window.width(), 2048);
    if (frame == 1) {
      EXPECT_EQ(plate.data_window, (PixelBox{654, 245, 1564, 1120}));
    }
    EXPECT_EQ(plate.view, "right");  // the first name in multiView is the default view
    EXPECT_THAT(plate.source_channels, ::testing::ElementsAre("R", "G", "B", "A"));
    EXPECT_TRUE(plate.has_alpha);
    EXPECT_TRUE(plate.premultiplied);
    EXPECT_EQ(plate.rgba.size(), std::size_t(s.width) * s.height * 4);
    EXPECT_EQ(plate.find_attribute("multiView"), nullptr);  // structural, not carried
    ASSERT_NE(plate.find_attribute("screenWindowWidth"), nullptr);
    const int x = s.x + s.width / 2, y = s.y + s.height / 2 + frame;
    const auto want = oiio_pixel(path, x, y, {"R", "G", "B", "A"});
    for (int c = 0; c < 4; ++c) EXPECT_FLOAT_EQ(plate.pixel(x, y)[c], want[c]) << frame;
  }
}

TEST(ExrPlateReader, BeachballLeftViewIsSelectable) {
  RIVULET_REQUIRE_PLATES(plates);
  const auto path = plates + "/Beachball/singlepart.0004.exr";
  PlateReadOptions options;
  options.selection.view = "left";
  const Plate left = read_plate(path, options);
  const Plate right = read_plate(path);
  EXPECT_EQ(left.view, "left");
  EXPECT_THAT(left.source_channels, ::testing::ElementsAre("left.R", "left.G", "left.B", "left.A"));
  EXPECT_EQ(left.data_window, right.data_window);
  long differing = 0;
  for (std::size_t i = 0; i < left.rgba.size(); ++i) differing += left.rgba[i] != right.rgba[i];
  EXPECT_GT(differing, 1000);  // the eyes see different pictures
  const PixelBox& dw = left.data_window;
  for (int y : {dw.min_y + 100, dw.min_y + 400, dw.max_y - 100}) {
    const int x = dw.min_x + dw.width() / 2;
    const auto want = oiio_pixel(path, x, y, {"left.R", "left.G", "left.B", "left.A"});
    for (int c = 0; c < 4; ++c) EXPECT_FLOAT_EQ(left.pixel(x, y)[c], want[c]);
  }
}

TEST(ExrPlateReader, BeachballUnknownViewAndNonColourLayerListWhatExists) {
  RIVULET_REQUIRE_PLATES(plates);
  const auto path = plates + "/Beachball/singlepart.0001.exr";
  PlateReadOptions options;
  options.selection.view = "centre";
  try {
    read_plate(path, options);
    FAIL();
  } catch (const IoError& e) {
    EXPECT_THAT(e.what(), HasSubstr("no view 'centre'; its views: 'right', 'left'"));
    EXPECT_THAT(e.what(), HasSubstr("singlepart.0001.exr"));
  }
  options.selection = {"disparityL", "", ""};
  try {
    read_plate(path, options);
    FAIL();
  } catch (const IoError& e) {
    EXPECT_THAT(e.what(), HasSubstr("layer 'disparityL'"));
    EXPECT_THAT(e.what(), HasSubstr("'forward'"));
  }
  const auto contents = exr_plate_contents(path);
  EXPECT_THAT(contents.views, ::testing::ElementsAre("right", "left"));
  EXPECT_THAT(contents.layers, ::testing::IsSupersetOf({"", "disparityL", "forward"}));
}

TEST(ExrPlateReader, LayersAreSelectedByName) {
  const auto dir = testing::temp_folder("layers");
  Imf::Header header(Imath::Box2i({0, 0}, {15, 7}), Imath::Box2i({0, 0}, {15, 7}));
  testing::write_test_exr(dir + "/l.exr", header,
                          {"R", "G", "B", "spec.R", "spec.G", "spec.B", "spec.A"});
  PlateReadOptions options;
  options.selection.layer = "spec";
  const Plate spec = read_plate(dir + "/l.exr", options);
  EXPECT_TRUE(spec.has_alpha);
  EXPECT_FLOAT_EQ(spec.pixel(5, 3)[0], test_value(3, 5, 3));
  EXPECT_FLOAT_EQ(spec.pixel(5, 3)[3], test_value(6, 5, 3));
  const Plate main = read_plate(dir + "/l.exr");
  EXPECT_FALSE(main.has_alpha);
  EXPECT_FLOAT_EQ(main.pixel(5, 3)[2], test_value(2, 5, 3));
  EXPECT_EQ(main.pixel(5, 3)[3], 1.0f);  // no alpha channel: opaque
}

TEST(ExrPlateReader, MultiPartViewsAndPartNamedLayers) {
  const auto dir = testing::temp_folder("multipart");
  const std::string path = dir + "/mp.exr";
  const Imath::Box2i window({0, 0}, {7, 3});
  std::vector<Imf::Header> headers;
  for (const char* name : {"left", "right", "matte"}) {
    Imf::Header h(window, window);
    h.setName(name);
    h.setType(Imf::SCANLINEIMAGE);
    if (std::string(name) != "matte") h.setView(name);
    for (const char* c : {"R", "G", "B"}) h.channels().insert(c, Imf::Channel(Imf::FLOAT));
    headers.push_back(h);
  }
  {
    Imf::MultiPartOutputFile out(path.c_str(), headers.data(), int(headers.size()));
    for (int p = 0; p < 3; ++p) {
      std::vector<float> plane(32, 0.1f * (p + 1));  // part p holds 0.1·(p+1) everywhere
      Imf::FrameBuffer fb;
      for (const char* c : {"R", "G", "B"})
        fb.insert(c, Imf::Slice::Make(Imf::FLOAT, plane.data(), window, 4, 32));
      Imf::OutputPart part(out, p);
      part.setFrameBuffer(fb);
      part.writePixels(4);
    }
  }
  EXPECT_FLOAT_EQ(read_plate(path).pixel(2, 2)[0], 0.1f);  // first view is the default
  PlateReadOptions options;
  options.selection.view = "right";
  EXPECT_FLOAT_EQ(read_plate(path, options).pixel(2, 2)[1], 0.2f);
  options.selection = {"matte", "", ""};
  EXPECT_FLOAT_EQ(read_plate(path, options).pixel(2, 2)[2], 0.3f);
}

TEST(ExrPlateReader, MetadataIsCarriedAndWritesBack) {
  const auto dir = testing::temp_folder("metadata");
  Imf::Header header(8, 4);
  Imf::addTimeCode(header, Imf::TimeCode(1, 2, 3, 4));
  Imf::addFramesPerSecond(header, Imf::Rational(24000, 1001));
  Imf::addChromaticities(header, Imf::Chromaticities());  // Rec.709
  Imf::addOwner(header, "rivulet tests");
  Imf::addIsoSpeed(header, 800.0f);
  header.pixelAspectRatio() = 2.0f;
  testing::write_test_exr(dir + "/m.exr", header, {"R", "G", "B"});
  const Plate plate = read_plate(dir + "/m.exr");
  EXPECT_FLOAT_EQ(plate.pixel_aspect, 2.0f);
  ASSERT_TRUE(plate.chromaticities.has_value());
  EXPECT_FLOAT_EQ((*plate.chromaticities)[0], 0.64f);
  EXPECT_FLOAT_EQ((*plate.chromaticities)[7], 0.3290f);

  Imf::Header out(8, 4);
  copy_metadata_to(plate, out, true);
  ASSERT_TRUE(Imf::hasTimeCode(out));
  EXPECT_EQ(Imf::timeCode(out).hours(), 1);
  EXPECT_EQ(Imf::timeCode(out).frame(), 4);
  EXPECT_EQ(Imf::framesPerSecond(out).n, 24000);
  EXPECT_EQ(Imf::framesPerSecond(out).d, 1001u);
  EXPECT_EQ(Imf::owner(out), "rivulet tests");
  EXPECT_FLOAT_EQ(Imf::isoSpeed(out), 800.0f);
  EXPECT_TRUE(Imf::hasChromaticities(out));
  Imf::Header no_chroma(8, 4);
  copy_metadata_to(plate, no_chroma, false);
  EXPECT_FALSE(Imf::hasChromaticities(no_chroma));
  EXPECT_TRUE(Imf::hasTimeCode(no_chroma));
}

TEST(ExrPlateReader, OverscanDataWindowKeepsItsPixels) {
  const auto dir = testing::temp_folder("overscan");
  Imf::Header header(Imath::Box2i({0, 0}, {7, 5}), Imath::Box2i({-4, -2}, {9, 7}));
  testing::write_test_exr(dir + "/o.exr", header, {"R", "G", "B"});
  const Plate plate = read_plate(dir + "/o.exr");
  EXPECT_EQ(plate.data_window, (PixelBox{-4, -2, 9, 7}));
  EXPECT_EQ(plate.display_window, (PixelBox{0, 0, 7, 5}));
  EXPECT_FLOAT_EQ(plate.pixel(-4, -2)[0], test_value(0, -4, -2));
  EXPECT_FLOAT_EQ(plate.pixel(9, 7)[1], test_value(1, 9, 7));
}

TEST(ExrPlateReader, LuminanceOnlyBecomesGrey) {
  const auto dir = testing::temp_folder("grey");
  testing::write_test_exr(dir + "/y.exr", Imf::Header(6, 6), {"Y"});
  const Plate plate = read_plate(dir + "/y.exr");
  for (int c = 0; c < 3; ++c) EXPECT_FLOAT_EQ(plate.pixel(3, 4)[c], test_value(0, 3, 4));
}

TEST(ExrPlateReader, LuminanceChromaDecodesToRgbWithTheFilesLuminance) {
  RIVULET_REQUIRE_PLATES(plates);
  const auto path = plates + "/LuminanceChroma/Garden.exr";
  const Plate plate = read_plate(path);
  // The Y channel as stored, read with OpenEXR's plain interface.
  Imf::InputFile raw(path.c_str());
  const Imath::Box2i dw = raw.header().dataWindow();
  const int w = dw.max.x - dw.min.x + 1, h = dw.max.y - dw.min.y + 1;
  std::vector<float> y(std::size_t(w) * h);
  Imf::FrameBuffer fb;
  fb.insert("Y", Imf::Slice::Make(Imf::FLOAT, y.data(), dw, 4, 4 * std::size_t(w)));
  raw.setFrameBuffer(fb);
  raw.readPixels(dw.min.y, dw.max.y);
  int checked = 0;
  for (int py = dw.min.y + 10; py <= dw.max.y; py += 97) {
    for (int px = dw.min.x + 10; px <= dw.max.x; px += 89) {
      const float* p = plate.pixel(px, py);
      const double luminance = 0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2];
      const double stored = y[std::size_t(py - dw.min.y) * w + (px - dw.min.x)];
      EXPECT_NEAR(luminance, stored, 0.02 * stored + 1e-3) << px << "," << py;
      ++checked;
    }
  }
  EXPECT_GT(checked, 10);
}

TEST(ExrPlateReader, CarrotsCarryAp0ChromaticitiesAndCameraAttributes) {
  RIVULET_REQUIRE_PLATES(plates);
  const Plate plate = read_plate(plates + "/ScanLines/Carrots.exr");
  ASSERT_TRUE(plate.chromaticities.has_value());
  EXPECT_FLOAT_EQ((*plate.chromaticities)[0], 0.7347f);
  EXPECT_FLOAT_EQ((*plate.chromaticities)[5], -0.077f);
  for (const char* name : {"cameraMake", "cameraModel", "lensModel", "aperture", "isoSpeed",
                           "expTime", "chromaticities", "adoptedNeutral"}) {
    EXPECT_NE(plate.find_attribute(name), nullptr) << name;
  }
}

TEST(ExrPlateReader, CandleGlassIsPremultipliedWithLightInZeroAlpha) {
  RIVULET_REQUIRE_PLATES(plates);
  const Plate plate = read_plate(plates + "/ScanLines/CandleGlass.exr");
  EXPECT_TRUE(plate.premultiplied);
  long emissive = 0;  // A == 0 with RGB != 0: light that covers nothing (premultiplied only)
  for (std::size_t i = 0; i < plate.rgba.size(); i += 4) {
    emissive += plate.rgba[i + 3] == 0.0f && plate.rgba[i] > 0.0f;
  }
  EXPECT_GT(emissive, 0);
}

TEST(ExrPlateReader, TiledAndDisplayWindowFilesMatchOiio) {
  RIVULET_REQUIRE_PLATES(plates);
  std::vector<std::string> files = {plates + "/Tiles/GoldenGate.exr"};
  for (int i = 1; i <= 16; ++i)
    files.push_back(fmt::format("{}/DisplayWindow/t{:02d}.exr", plates, i));
  for (const auto& path : files) {
    const Plate plate = read_plate(path);
    auto in = OIIO::ImageInput::open(path);
    ASSERT_TRUE(in) << path;
    const OIIO::ImageSpec& s = in->spec();
    EXPECT_EQ(plate.data_window, (PixelBox{s.x, s.y, s.x + s.width - 1, s.y + s.height - 1}))
        << path;
    EXPECT_EQ(plate.display_window, (PixelBox{s.full_x, s.full_y, s.full_x + s.full_width - 1,
                                              s.full_y + s.full_height - 1}))
        << path;
    EXPECT_FLOAT_EQ(plate.pixel_aspect, s.get_float_attribute("PixelAspectRatio", 1.0f)) << path;
    const int x = s.x + s.width / 2, y = s.y + s.height / 3;
    const auto want = oiio_pixel(path, x, y, {"R", "G", "B"});
    for (int c = 0; c < 3; ++c) EXPECT_FLOAT_EQ(plate.pixel(x, y)[c], want[c]) << path;
  }
}

}  // namespace
}  // namespace rivulet::io
