// The picture EXR writer, read back with OpenEXR: every value (half where asked, float where
// asked), both windows, channel types, ZIP, the metadata carried and named, and an unwritable
// path refused with its name and no file left behind.
#include "rivulet/io/exr_image_writer.h"

#include <filesystem>
#include <memory>
#include <vector>

#include <Imath/half.h>
#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfInputFile.h>
#include <OpenEXR/ImfIntAttribute.h>
#include <OpenEXR/ImfStandardAttributes.h>
#include <OpenEXR/ImfStringAttribute.h>
#include <gtest/gtest.h>

#include "rivulet/core/error.h"
#include "temp_dir_fixture.h"

namespace rivulet::io {
namespace {

using ExrImageWriterTest = TempDirTest;

constexpr PixelBox kData{2, 1, 5, 2};  // 4 x 2 pixels inside a 10 x 6 frame

// RGB value of pixel index i, channel c: distinct and not exact in half (1/3 steps).
float value(std::size_t i, int c) {
  return static_cast<float>(i) / 3.0f + static_cast<float>(c) * 10.0f;
}

std::vector<float> read_channel(const Imf::InputFile& in, const char* name) {
  const Imath::Box2i dw = in.header().dataWindow();
  const std::size_t w = dw.max.x - dw.min.x + 1, h = dw.max.y - dw.min.y + 1;
  std::vector<float> out(w * h);
  Imf::FrameBuffer fb;
  fb.insert(name, Imf::Slice::Make(Imf::FLOAT, out.data(), dw, sizeof(float), sizeof(float) * w));
  auto& file = const_cast<Imf::InputFile&>(in);
  file.setFrameBuffer(fb);
  file.readPixels(dw.min.y, dw.max.y);
  return out;
}

TEST_F(ExrImageWriterTest, ValuesWindowsTypesAndMetadataReadBack) {
  std::vector<float> rgb(8 * 3), st(8 * 2);
  for (std::size_t i = 0; i < 8; ++i) {
    for (int c = 0; c < 3; ++c) rgb[i * 3 + c] = value(i, c);
    st[i * 2] = value(i, 5);
    st[i * 2 + 1] = -value(i, 6);
  }
  Plate plate;  // metadata to carry; its chromaticities left out on request
  plate.metadata.push_back({"owner", std::make_shared<Imf::StringAttribute>("plate")});
  plate.metadata.push_back({"chromaticities", std::make_shared<Imf::ChromaticitiesAttribute>()});
  ExrImage image;
  image.display_window = {0, 0, 9, 5};
  image.data_window = kData;
  image.groups.push_back({{"R", "G", "B"}, rgb.data(), 3, true});
  image.groups.push_back({{"st.s", "st.t"}, st.data(), 2, false});
  image.metadata.carried_from = &plate;
  image.metadata.carry_chromaticities = false;
  image.metadata.fps = 24.0;
  image.metadata.strings = {{"oiio:ColorSpace", "ACEScg"}};
  image.metadata.ints = {{"rivulet/frame", 1001}};
  const std::string path = (dir / "image.exr").string();
  write_exr_image(path, image);

  Imf::InputFile in(path.c_str());
  const Imf::Header& h = in.header();
  EXPECT_EQ(h.displayWindow(), Imath::Box2i({0, 0}, {9, 5}));
  EXPECT_EQ(h.dataWindow(), Imath::Box2i({2, 1}, {5, 2}));
  EXPECT_EQ(h.compression(), Imf::ZIP_COMPRESSION);
  EXPECT_EQ(h.channels().findChannel("G")->type, Imf::HALF);
  EXPECT_EQ(h.channels().findChannel("st.t")->type, Imf::FLOAT);
  EXPECT_EQ(h.typedAttribute<Imf::StringAttribute>("owner").value(), "plate");
  EXPECT_TRUE(h.find("chromaticities") == h.end());
  EXPECT_EQ(h.typedAttribute<Imf::StringAttribute>("oiio:ColorSpace").value(), "ACEScg");
  EXPECT_EQ(h.typedAttribute<Imf::IntAttribute>("rivulet/frame").value(), 1001);
  ASSERT_TRUE(Imf::hasFramesPerSecond(h));
  EXPECT_EQ(Imf::framesPerSecond(h).n, 24000);
  EXPECT_EQ(Imf::framesPerSecond(h).d, 1000u);
  const std::vector<float> g = read_channel(in, "G"), t = read_channel(in, "st.t");
  for (std::size_t i = 0; i < 8; ++i) {
    EXPECT_EQ(g[i], static_cast<float>(Imath::half(value(i, 1)))) << i;
    EXPECT_EQ(t[i], -value(i, 6)) << i;
  }
}

TEST_F(ExrImageWriterTest, AnUnwritableFolderIsNamedAndLeavesNoFile) {
  std::vector<float> rgb(8 * 3, 0.5f);
  ExrImage image;
  image.display_window = image.data_window = kData;
  image.groups.push_back({{"R", "G", "B"}, rgb.data(), 3, true});
  const std::string path = (dir / "missing" / "image.exr").string();
  try {
    write_exr_image(path, image);
    FAIL() << "expected IoError";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
  EXPECT_FALSE(std::filesystem::exists(path));
}

TEST_F(ExrImageWriterTest, AGroupWithoutPixelsIsRefused) {
  ExrImage image;
  image.display_window = image.data_window = kData;
  image.groups.push_back({{"R", "G", "B"}, nullptr, 3, true});
  const std::string path = (dir / "none.exr").string();
  EXPECT_THROW(write_exr_image(path, image), IoError);
  EXPECT_FALSE(std::filesystem::exists(path));
}

}  // namespace
}  // namespace rivulet::io
