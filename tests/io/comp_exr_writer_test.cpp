// The comp frame's channels: R, G, B (A when asked) and the layers under Nuke's names, over the
// beauty's windows, with the plate's metadata; values read back with OpenEXR.
#include "rivulet/io/comp_exr_writer.h"

#include <string>
#include <vector>

#include <Imath/half.h>
#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfInputFile.h>
#include <OpenEXR/ImfStandardAttributes.h>
#include <OpenEXR/ImfStringAttribute.h>
#include <gtest/gtest.h>

#include "error_text.h"
#include "rivulet/core/error.h"
#include "temp_dir_fixture.h"

namespace rivulet::io {
namespace {

using CompExrWriterTest = TempDirTest;

Plate rgba_image(float base) {
  Plate p;
  p.display_window = {0, 0, 19, 9};
  p.data_window = {4, 3, 7, 4};  // 4 x 2
  p.rgba.resize(8 * 4);
  for (std::size_t i = 0; i < p.rgba.size(); ++i) p.rgba[i] = base + 0.125f * i;
  return p;
}

float read_pixel(const std::string& path, const char* channel, int x, int y) {
  Imf::InputFile in(path.c_str());
  const Imath::Box2i dw = in.header().dataWindow();
  const std::size_t w = dw.max.x - dw.min.x + 1, h = dw.max.y - dw.min.y + 1;
  std::vector<float> out(w * h);
  Imf::FrameBuffer fb;
  fb.insert(channel,
            Imf::Slice::Make(Imf::FLOAT, out.data(), dw, sizeof(float), sizeof(float) * w));
  in.setFrameBuffer(fb);
  in.readPixels(dw.min.y, dw.max.y);
  return out[(y - dw.min.y) * w + (x - dw.min.x)];
}

TEST_F(CompExrWriterTest, LayersUnderNukesNamesOverTheBeautysWindows) {
  const Plate beauty = rgba_image(0.0f), drops = rgba_image(100.0f), trails = rgba_image(200.0f);
  std::vector<float> stmap(8 * 2);
  for (std::size_t i = 0; i < stmap.size(); ++i) stmap[i] = 0.1f * i;
  Plate plate;
  plate.metadata.push_back({"owner", std::make_shared<Imf::StringAttribute>("the plate")});
  ExrMetadata meta;
  meta.carried_from = &plate;
  meta.strings = {{"rivulet/commandLine", "rivulet comp ..."}};
  const std::string path = (dir / "comp.exr").string();
  write_comp_exr(path, {&beauty, &drops, &trails, &stmap}, meta, CompExrOptions{});

  Imf::InputFile in(path.c_str());
  EXPECT_EQ(in.header().displayWindow(), Imath::Box2i({0, 0}, {19, 9}));
  EXPECT_EQ(in.header().dataWindow(), Imath::Box2i({4, 3}, {7, 4}));
  for (const char* c :
       {"R", "G", "B", "A", "drops.R", "drops.A", "trails.B", "trails.A", "stmap.R", "stmap.G"}) {
    EXPECT_NE(in.header().channels().findChannel(c), nullptr) << c;
  }
  EXPECT_EQ(in.header().channels().findChannel("drops.G")->type, Imf::HALF);
  EXPECT_EQ(in.header().channels().findChannel("stmap.G")->type, Imf::FLOAT);
  EXPECT_EQ(in.header().typedAttribute<Imf::StringAttribute>("owner").value(), "the plate");
  // Pixel (5, 4) is index 5 of the data window: R at 20, A at 23; stmap.G at 11.
  EXPECT_EQ(read_pixel(path, "B", 5, 4), static_cast<float>(Imath::half(0.125f * 22)));
  EXPECT_EQ(read_pixel(path, "drops.A", 5, 4), static_cast<float>(Imath::half(100 + 0.125f * 23)));
  EXPECT_EQ(read_pixel(path, "stmap.G", 5, 4), 0.1f * 11);
}

TEST_F(CompExrWriterTest, NoAlphaNoLayersAndFloatOnRequest) {
  const Plate beauty = rgba_image(0.3f);
  const std::string path = (dir / "plain.exr").string();
  CompExrOptions options;
  options.alpha = false;
  options.half = false;
  write_comp_exr(path, {&beauty}, ExrMetadata{}, options);
  Imf::InputFile in(path.c_str());
  int channels = 0;
  for (auto it = in.header().channels().begin(); it != in.header().channels().end(); ++it) {
    ++channels;
    EXPECT_EQ(it.channel().type, Imf::FLOAT) << it.name();
  }
  EXPECT_EQ(channels, 3);
  EXPECT_EQ(read_pixel(path, "G", 4, 3), 0.3f + 0.125f);
}

TEST_F(CompExrWriterTest, ALayerOfTheWrongSizeIsNamed) {
  const Plate beauty = rgba_image(0.0f);
  const std::vector<float> stmap(3);
  const std::string path = (dir / "bad.exr").string();
  EXPECT_EQ(test::error_text<IoError>([&] {
              write_comp_exr(path, {&beauty, nullptr, nullptr, &stmap}, {}, CompExrOptions{});
            }),
            "cannot write '" + path + "': the stmap layer has 3 values, expected 16");
}

}  // namespace
}  // namespace rivulet::io
