// Tests of the AOV EXR reader: round trip through the writer, and refusals that name the file and
// what is wrong (missing channel or attribute, not an EXR, truncated).
#include "rivulet/io/aov_reader.h"

#include <filesystem>
#include <fstream>
#include <iterator>

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFloatAttribute.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfOutputFile.h>
#include <OpenEXR/ImfStringAttribute.h>
#include <OpenEXR/ImfVecAttribute.h>
#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "rivulet/core/error.h"
#include "rivulet/io/aov_writer.h"
#include "temp_dir_fixture.h"

namespace rivulet::io {
namespace {

namespace fs = std::filesystem;
using field::AovChannel;
using ::testing::HasSubstr;

class AovReader : public TempDirTest {
 protected:
  static field::AovFrame frame() {
    field::AovFrame f;
    f.resize(5, 3);
    for (std::size_t c = 0; c < field::kAovChannelCount; ++c)
      for (std::size_t k = 0; k < 15; ++k) f.planes[c][k] = static_cast<float>(c * 100 + k) / 8;
    f.plane(AovChannel::Thickness)[4] = 3.3e-7f;
    return f;
  }
  static AovHeader header() {
    AovHeader h;
    h.frame = 7;
    h.fps = 25;
    h.pane_width_m = 0.5;
    h.pane_height_m = 0.25;
    h.drops_side = sim::DropsSide::Far;
    h.glass_thickness_m = 0.004;
    h.version = "0.1.0";
    h.config_hash = "feed";
    h.command_line = "rivulet sim";
    return h;
  }
  // An EXR with some rivulet channels and attributes but not all.
  std::string partial(bool with_mask, bool with_side) const {
    const std::string path = (dir / "partial.exr").string();
    Imf::Header h(2, 2);
    h.insert(kAttrPaneSize, Imf::V2fAttribute(Imath::V2f(1, 1)));
    if (with_side) h.insert(kAttrDropsSide, Imf::StringAttribute("near"));
    h.insert(kAttrGlassThickness, Imf::StringAttribute("thick"));  // wrong type
    std::vector<float> px(4, 0.5f);
    Imf::FrameBuffer fb;
    for (const char* name : {"mask.Y", "thickness.Y"}) {
      if (!with_mask && std::string(name) == "mask.Y") continue;
      h.channels().insert(name, Imf::Channel(Imf::FLOAT));
      fb.insert(name, Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(px.data()), 4, 8));
    }
    Imf::OutputFile out(path.c_str(), h);
    out.setFrameBuffer(fb);
    out.writePixels(2);
    return path;
  }
};

TEST_F(AovReader, RoundTripsPixelsAndHeader) {
  const std::string path = (dir / "a.exr").string();
  write_aov_exr(path, frame(), header());
  const AovImage img = read_aov_exr(path);
  ASSERT_EQ(img.frame.width, 5);
  ASSERT_EQ(img.frame.height, 3);
  const field::AovFrame f = frame();
  for (std::size_t c = 0; c < field::kAovChannelCount; ++c)
    for (std::size_t k = 0; k < 15; ++k)
      ASSERT_EQ(img.frame.planes[c][k], f.planes[c][k]) << field::kAovChannelNames[c] << k;
  EXPECT_EQ(img.header.frame, 7);
  EXPECT_DOUBLE_EQ(img.header.fps, 25);
  EXPECT_FLOAT_EQ(static_cast<float>(img.header.pane_width_m), 0.5f);
  EXPECT_FLOAT_EQ(static_cast<float>(img.header.pane_height_m), 0.25f);
  EXPECT_EQ(img.header.drops_side, sim::DropsSide::Far);
  EXPECT_FLOAT_EQ(static_cast<float>(img.header.glass_thickness_m), 0.004f);
  EXPECT_EQ(img.header.version, "0.1.0");
  EXPECT_EQ(img.header.config_hash, "feed");
  EXPECT_EQ(img.header.command_line, "rivulet sim");
  EXPECT_EQ(read_aov_header(path).drops_side, sim::DropsSide::Far);
}

TEST_F(AovReader, ReadsOnlyTheChannelsAskedFor) {
  const std::string path = (dir / "a.exr").string();
  write_aov_exr(path, frame(), header());
  const AovImage img = read_aov_exr(path, {AovChannel::Mask, AovChannel::ForwardV});
  EXPECT_EQ(img.frame.plane(AovChannel::Mask), frame().plane(AovChannel::Mask));
  EXPECT_EQ(img.frame.plane(AovChannel::ForwardV), frame().plane(AovChannel::ForwardV));
  EXPECT_TRUE(img.frame.plane(AovChannel::Thickness).empty());
}

TEST_F(AovReader, MistypedAttributeIsNamed) {
  const std::string path = partial(false, true);
  try {
    read_aov_exr(path.c_str(), {AovChannel::Thickness, AovChannel::Mask});
    FAIL();
  } catch (const IoError& e) {
    // The glass thickness attribute has the wrong type: that is found first.
    EXPECT_THAT(e.what(), HasSubstr(path));
    EXPECT_THAT(e.what(), HasSubstr("rivulet/glassThickness has type string, expected float"));
  }
}

TEST_F(AovReader, MissingAttributeAndChannelAreNamed) {
  try {
    read_aov_header(partial(true, false));
    FAIL();
  } catch (const IoError& e) {
    EXPECT_THAT(e.what(), HasSubstr("partial.exr': attribute rivulet/dropsSide is missing"));
  }
  const std::string path = (dir / "nomask.exr").string();
  {
    field::AovFrame f = frame();
    write_aov_exr(path, f, header());
  }
  // Rewrite without forward.u: copy through OpenEXR with one channel dropped.
  const std::string cut = (dir / "cut.exr").string();
  {
    AovImage img = read_aov_exr(path);
    Imf::Header h(5, 3);
    h.insert(kAttrPaneSize, Imf::V2fAttribute(Imath::V2f(1, 1)));
    h.insert(kAttrDropsSide, Imf::StringAttribute("far"));
    h.insert(kAttrGlassThickness, Imf::FloatAttribute(0.005f));
    Imf::FrameBuffer fb;
    for (std::size_t c = 0; c < field::kAovChannelCount; ++c) {
      if (static_cast<AovChannel>(c) == AovChannel::ForwardU) continue;
      h.channels().insert(field::kAovChannelNames[c], Imf::Channel(Imf::FLOAT));
      fb.insert(field::kAovChannelNames[c],
                Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(img.frame.planes[c].data()), 4, 20));
    }
    Imf::OutputFile out(cut.c_str(), h);
    out.setFrameBuffer(fb);
    out.writePixels(3);
  }
  try {
    read_aov_exr(cut);
    FAIL();
  } catch (const IoError& e) {
    EXPECT_STREQ(e.what(), fmt::format("AOV '{}': channel forward.u is missing", cut).c_str());
  }
}

// A damaged size of a string attribute (found by the AOV fuzz target) had OpenEXR's C++ reader
// allocate and clear 2 GB before anything failed; the header is weighed against the file first.
TEST_F(AovReader, AnAttributeLargerThanTheFileIsRefusedBeforeItIsRead) {
  const std::string path = (dir / "a.exr").string();
  write_aov_exr(path, frame(), header());
  std::ifstream in(path, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string attribute("rivulet/version\0string\0", 23);
  const std::size_t at = bytes.find(attribute);
  ASSERT_NE(at, std::string::npos);
  bytes.replace(at + attribute.size(), 4, std::string("\xff\xff\xff\x7f", 4));
  const std::string damaged = (dir / "damaged.exr").string();
  std::ofstream(damaged, std::ios::binary) << bytes;
  for (auto read : {+[](const std::string& p) { read_aov_header(p); },
                    +[](const std::string& p) { read_aov_exr(p); }}) {
    try {
      read(damaged);
      ADD_FAILURE() << "a damaged header was read";
    } catch (const IoError& e) {
      EXPECT_EQ(std::string(e.what()).rfind("AOV '" + damaged + "': ", 0), 0u) << e.what();
      EXPECT_LT(std::string(e.what()).size(), 400u);
    }
  }
}

TEST_F(AovReader, NotAnExrMissingAndTruncatedFilesAreIoErrors) {
  const std::string missing = (dir / "none.exr").string();
  try {
    read_aov_exr(missing);
    FAIL();
  } catch (const IoError& e) {
    EXPECT_STREQ(e.what(), fmt::format("AOV '{}': file does not exist", missing).c_str());
  }
  const std::string text = (dir / "text.exr").string();
  std::ofstream(text) << "this is not an image\n";
  try {
    read_aov_exr(text);
    FAIL();
  } catch (const IoError& e) {
    EXPECT_THAT(e.what(), HasSubstr(text));
  }
  const std::string path = (dir / "a.exr").string();
  field::AovFrame big;
  big.resize(64, 64);
  for (auto& p : big.planes)
    for (std::size_t k = 0; k < p.size(); ++k) p[k] = static_cast<float>(k % 97);
  write_aov_exr(path, big, header(), AovCompression::None);
  fs::resize_file(path, fs::file_size(path) / 2);
  try {
    read_aov_exr(path);
    FAIL();
  } catch (const IoError& e) {
    EXPECT_THAT(e.what(), HasSubstr(path));
  }
}

}  // namespace
}  // namespace rivulet::io
