// Tests of the AOV EXR writer, read back by tools no one here wrote: exrheader, oiiotool and
// OpenImageIO's Python module (run by /usr/bin/python3), and by OpenEXR itself.
#include "rivulet/io/aov_writer.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfInputFile.h>
#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "rivulet/core/error.h"
#include "temp_dir_fixture.h"

namespace rivulet::io {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

std::string run(const std::string& cmd) {
  std::string out;
  std::unique_ptr<FILE, int (*)(FILE*)> p(::popen((cmd + " 2>&1").c_str(), "r"), ::pclose);
  if (!p) return out;
  char buf[4096];
  while (std::size_t n = std::fread(buf, 1, sizeof buf, p.get())) out.append(buf, n);
  return out;
}

class AovWriter : public TempDirTest {
 protected:
  // A 6x4 frame whose channel c at pixel (i, j) holds (c + 1) * 0.5 + i * 0.25 - j (exact in half).
  static field::AovFrame pattern() {
    field::AovFrame f;
    f.resize(6, 4);
    for (std::size_t c = 0; c < field::kAovChannelCount; ++c)
      for (int j = 0; j < 4; ++j)
        for (int i = 0; i < 6; ++i) f.planes[c][j * 6 + i] = (c + 1) * 0.5f + i * 0.25f - j;
    f.plane(field::AovChannel::Thickness)[0] = 1.2345678e-4f;  // needs float, not half
    return f;
  }
  static AovHeader header() {
    AovHeader h;
    h.frame = 1001;
    h.fps = 24000.0 / 1001;
    h.pane_width_m = 1.2;
    h.pane_height_m = 0.8;
    h.drops_side = sim::DropsSide::Near;
    h.glass_thickness_m = 0.005;
    h.version = "0.1.0";
    h.config_hash = "abc123";
    h.command_line = "rivulet sim --config c.yaml";
    return h;
  }
};

TEST_F(AovWriter, ChannelsTypesAndAttributesAsOpenExrSeesThem) {
  const std::string path = (dir / "a.0001.exr").string();
  write_aov_exr(path, pattern(), header(), AovCompression::Piz);
  Imf::InputFile in(path.c_str());
  const Imf::Header& h = in.header();
  EXPECT_EQ(h.compression(), Imf::PIZ_COMPRESSION);
  EXPECT_EQ(h.displayWindow(), Imath::Box2i(Imath::V2i(0, 0), Imath::V2i(5, 3)));
  EXPECT_EQ(h.dataWindow(), h.displayWindow());
  // 1.2 m over 6 px wide, 0.8 m over 4 px high: square pixels.
  EXPECT_FLOAT_EQ(h.pixelAspectRatio(), 1.0f);
  int count = 0;
  for (auto it = h.channels().begin(); it != h.channels().end(); ++it, ++count) {
    const std::string name = it.name();
    EXPECT_EQ(it.channel().type,
              name == "thickness.Y" || name == "mass.Y" || name == "id.Y" ? Imf::FLOAT : Imf::HALF)
        << name;
  }
  EXPECT_EQ(count, 13);
  // No temporary left beside it.
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);
}

TEST_F(AovWriter, ExrheaderAndOiiotoolListChannelsAndAttributes) {
  const std::string path = (dir / "a.0001.exr").string();
  write_aov_exr(path, pattern(), header());
  const std::string eh = run("exrheader " + path);
  for (const char* s :
       {"zip", "framesPerSecond", "24000/1001", "rivulet/frame", "1001", "rivulet/paneSize",
        "(1.2 0.8)", "rivulet/dropsSide", "\"near\"", "rivulet/glassThickness", "0.005",
        "rivulet/configHash", "\"abc123\"", "rivulet/commandLine", "rivulet/version",
        "thickness.Y, 32-bit floating", "mask.Y, 16-bit floating", "forward.v, 16-bit floating"})
    EXPECT_THAT(eh, HasSubstr(s));
  const std::string oi = run("oiiotool --info -v " + path);
  EXPECT_THAT(oi, ::testing::ContainsRegex("6 x +4, 13 channel"));
  // OpenEXR stores channels sorted by name.
  EXPECT_THAT(oi, HasSubstr("channel list: N.X (half), N.Y (half), N.Z (half), affinity.Y (half), "
                            "backward.u (half), backward.v (half), "
                            "forward.u (half), forward.v (half), id.Y (float), mask.Y (half), "
                            "mass.Y (float), "
                            "thickness.Y (float), wetness.Y (half)"));
  EXPECT_THAT(oi, HasSubstr("rivulet/paneSize: 1.2, 0.8"));
  EXPECT_THAT(oi, HasSubstr("rivulet/dropsSide: \"near\""));
  EXPECT_THAT(oi, HasSubstr("compression: \"zip\""));
}

TEST_F(AovWriter, PythonOpenImageIoReadsThePixels) {
  const std::string path = (dir / "a.0001.exr").string();
  write_aov_exr(path, pattern(), header(), AovCompression::Zips);
  const std::string out =
      run("/usr/bin/python3 -c \"import OpenImageIO as o; b = o.ImageBuf('" + path +
          "'); p = b.get_pixels(o.FLOAT); n = list(b.spec().channelnames); "
          "print(p[3, 5, n.index('N.X')], p[0, 0, n.index('thickness.Y')], p[2, 1, "
          "n.index('forward.v')])\"");
  // N.X is channel 2: 1.5 + 5*0.25 - 3 = -0.25; forward.v channel 9: 5 + 0.25 - 2 = 3.25.
  EXPECT_EQ(out, "-0.25 0.00012345678 3.25\n");
}

TEST_F(AovWriter, EveryLosslessCompressionRoundTripsExactly) {
  for (AovCompression c : {AovCompression::Zip, AovCompression::Zips, AovCompression::Piz,
                           AovCompression::Rle, AovCompression::None}) {
    const std::string path = (dir / fmt::format("c_{}.exr", aov_compression_name(c))).string();
    write_aov_exr(path, pattern(), header(), c);
    EXPECT_EQ(parse_aov_compression(aov_compression_name(c)), c);
    const std::string out = run("/usr/bin/python3 -c \"import OpenImageIO as o; b = o.ImageBuf('" +
                                path + "'); print(b.get_pixels(o.FLOAT).sum())\"");
    // Sum over 13 channels x 24 pixels of (c+1)/2 + i/4 - j, with pixel 0 of thickness replaced.
    double expect = 0;
    for (int ch = 0; ch < 13; ++ch)
      for (int j = 0; j < 4; ++j)
        for (int i = 0; i < 6; ++i) expect += (ch + 1) * 0.5 + i * 0.25 - j;
    expect += 1.2345678e-4 - 1.0;
    EXPECT_NEAR(std::stod(out), expect, 1e-3) << aov_compression_name(c);
  }
}

TEST(AovCompressionNames, LossyOnesAreRefusedWithTheReason) {
  try {
    parse_aov_compression("dwaa");
    FAIL();
  } catch (const UsageError& e) {
    EXPECT_THAT(e.what(), HasSubstr("lossy"));
    EXPECT_THAT(e.what(), HasSubstr("luminance"));
  }
  EXPECT_THROW(parse_aov_compression("b44"), UsageError);
  try {
    parse_aov_compression("zipp");
    FAIL();
  } catch (const UsageError& e) {
    EXPECT_THAT(e.what(), HasSubstr("'zipp' is unknown; expected zip, zips, piz, rle or none"));
  }
}

TEST_F(AovWriter, MissingFolderIsAnIoErrorNamingTheFile) {
  const std::string path = (dir / "nope" / "a.exr").string();
  try {
    write_aov_exr(path, pattern(), header());
    FAIL();
  } catch (const IoError& e) {
    EXPECT_THAT(e.what(), HasSubstr(path));
  }
}

TEST_F(AovWriter, WrongPlaneSizeIsRefused) {
  field::AovFrame f = pattern();
  f.plane(field::AovChannel::Mass).pop_back();
  EXPECT_THROW(write_aov_exr((dir / "x.exr").string(), f, header()), IoError);
  EXPECT_FALSE(fs::exists(dir / "x.exr"));
}

}  // namespace
}  // namespace rivulet::io
