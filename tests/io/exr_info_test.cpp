// exr_file_info: an EXR written here with OpenEXR's C++ API (known windows, channels, types,
// compression, attributes) is reported as written; damaged and foreign files are refused.
#include "rivulet/io/exr_info.h"

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfOutputFile.h>
#include <ImfRationalAttribute.h>
#include <ImfStringAttribute.h>
#include <ImfVecAttribute.h>

#include <filesystem>
#include <fstream>
#include <vector>

#include <gtest/gtest.h>

#include "rivulet/core/error.h"

namespace rivulet::io {
namespace {

namespace fs = std::filesystem;

class ExrInfoTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ =
        fs::temp_directory_path() /
        ("rivulet-exr-info-" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
         "-" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }

  /// 6x4 pixels at data window (10,20)-(15,23) inside a 64x32 display window, ZIP, with a
  /// float channel, a half channel and custom attributes.
  std::string write_sample() const {
    const std::string file = path("sample.exr");
    Imf::Header header(Imath::Box2i({0, 0}, {63, 31}), Imath::Box2i({10, 20}, {15, 23}));
    header.compression() = Imf::ZIP_COMPRESSION;
    header.channels().insert("thickness.Y", Imf::Channel(Imf::FLOAT));
    header.channels().insert("mask.Y", Imf::Channel(Imf::HALF));
    header.insert("rivulet/dropsSide", Imf::StringAttribute("far"));
    header.insert("rivulet/paneSize", Imf::V2fAttribute({1.5f, 0.75f}));
    header.insert("framesPerSecond", Imf::RationalAttribute(Imf::Rational(24, 1)));
    std::vector<float> thickness(24, 1.0f);
    std::vector<Imath::half> mask(24, Imath::half(0.5f));
    Imf::FrameBuffer fb;
    const int x0 = 10, y0 = 20, w = 6;
    fb.insert("thickness.Y",
              Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(thickness.data() - x0 - y0 * w),
                         sizeof(float), sizeof(float) * w));
    fb.insert("mask.Y", Imf::Slice(Imf::HALF, reinterpret_cast<char*>(mask.data() - x0 - y0 * w),
                                   sizeof(Imath::half), sizeof(Imath::half) * w));
    Imf::OutputFile out(file.c_str(), header);
    out.setFrameBuffer(fb);
    out.writePixels(4);
    return file;
  }

  fs::path dir_;
};

TEST_F(ExrInfoTest, ReportsWindowsChannelsCompressionAndAttributes) {
  const nlohmann::json info = exr_file_info(write_sample());
  ASSERT_EQ(info["parts"].size(), 1u);
  const nlohmann::json& part = info["parts"][0];
  EXPECT_EQ(part["storage"], "scanlineimage");
  EXPECT_EQ(part["compression"], "zip");
  EXPECT_EQ(part["dataWindow"]["min"], nlohmann::json({10, 20}));
  EXPECT_EQ(part["dataWindow"]["max"], nlohmann::json({15, 23}));
  EXPECT_EQ(part["dataWindow"]["width"], 6);
  EXPECT_EQ(part["dataWindow"]["height"], 4);
  EXPECT_EQ(part["displayWindow"]["width"], 64);
  EXPECT_EQ(part["displayWindow"]["height"], 32);
  ASSERT_EQ(part["channels"].size(), 2u);  // sorted by name in the file
  EXPECT_EQ(part["channels"][0]["name"], "mask.Y");
  EXPECT_EQ(part["channels"][0]["type"], "half");
  EXPECT_EQ(part["channels"][1]["name"], "thickness.Y");
  EXPECT_EQ(part["channels"][1]["type"], "float");
  const nlohmann::json& attrs = part["attributes"];
  EXPECT_EQ(attrs["rivulet/dropsSide"]["type"], "string");
  EXPECT_EQ(attrs["rivulet/dropsSide"]["value"], "far");
  EXPECT_EQ(attrs["rivulet/paneSize"]["type"], "v2f");
  EXPECT_FLOAT_EQ(attrs["rivulet/paneSize"]["value"][0].get<float>(), 1.5f);
  EXPECT_FLOAT_EQ(attrs["rivulet/paneSize"]["value"][1].get<float>(), 0.75f);
  EXPECT_EQ(attrs["framesPerSecond"]["type"], "rational");
  EXPECT_EQ(attrs["framesPerSecond"]["value"], nlohmann::json({24, 1}));
  EXPECT_EQ(attrs["compression"]["value"], "zip");
  EXPECT_EQ(attrs["lineOrder"]["value"], "increasingY");
}

TEST_F(ExrInfoTest, CompressionNamesFollowTheEnum) {
  EXPECT_EQ(exr_compression_name(0), "none");
  EXPECT_EQ(exr_compression_name(3), "zip");
  EXPECT_EQ(exr_compression_name(4), "piz");
  EXPECT_EQ(exr_compression_name(9), "dwab");
  EXPECT_EQ(exr_compression_name(42), "unknown (42)");
}

TEST_F(ExrInfoTest, TruncatedHeaderIsRefusedNamingTheFile) {
  const std::string good = write_sample();
  const std::string cut = path("cut.exr");
  {
    std::ifstream in(good, std::ios::binary);
    std::vector<char> bytes(40);
    in.read(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    std::ofstream(cut, std::ios::binary).write(bytes.data(), in.gcount());
  }
  try {
    exr_file_info(cut);
    FAIL() << "a 40-byte EXR header was accepted";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("cut.exr"), std::string::npos) << e.what();
  }
}

TEST_F(ExrInfoTest, MissingFileIsAnIoErrorNamingIt) {
  EXPECT_THROW(
      {
        try {
          exr_file_info(path("nope.exr"));
        } catch (const IoError& e) {
          EXPECT_NE(std::string(e.what()).find("nope.exr"), std::string::npos);
          throw;
        }
      },
      IoError);
}

}  // namespace
}  // namespace rivulet::io
