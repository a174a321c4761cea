// Tests of the map loader: code values normalised to 0-1 (8-bit v/255, 16-bit v/65535), float as
// stored, row 0 at the top, and refusals naming the file.
#include "rivulet/io/map_loader.h"

#include <filesystem>
#include <fstream>

#include <OpenImageIO/imageio.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "rivulet/core/error.h"
#include "temp_dir_fixture.h"

namespace rivulet::io {
namespace {

using ::testing::HasSubstr;

class MapLoader : public TempDirTest {
 protected:
  template <class T>
  std::string write(const std::string& name, OIIO::TypeDesc type, int w, int h, int nc,
                    const std::vector<T>& px) const {
    const std::string path = (dir / name).string();
    auto out = OIIO::ImageOutput::create(path);
    EXPECT_TRUE(out);
    OIIO::ImageSpec spec(w, h, nc, type);
    EXPECT_TRUE(out->open(path, spec));
    EXPECT_TRUE(out->write_image(type, px.data()));
    out->close();
    return path;
  }
};

TEST_F(MapLoader, EightBitPngGivesCodeValuesOver255TopRowFirst) {
  // 3x2 grey: top row 0, 51, 255; bottom row 102, 153, 204.
  const std::string path =
      write<unsigned char>("a.png", OIIO::TypeDesc::UINT8, 3, 2, 1, {0, 51, 255, 102, 153, 204});
  const sim::Map2D m = load_map(path);
  ASSERT_EQ(m.width, 3);
  ASSERT_EQ(m.height, 2);
  ASSERT_EQ(m.channels, 1);
  EXPECT_FLOAT_EQ(m.at(1, 0), 0.2f);
  EXPECT_FLOAT_EQ(m.at(2, 0), 1.0f);
  EXPECT_FLOAT_EQ(m.at(0, 1), 0.4f);
  // Map2D::sample takes v up: v near 1 is the top row.
  EXPECT_FLOAT_EQ(m.sample(0.5, 0.9), 0.2f);
  EXPECT_FLOAT_EQ(m.sample(0.5, 0.1), 0.6f);
}

TEST_F(MapLoader, SixteenBitTiffAndFloatExrKeepTheirMeaning) {
  const sim::Map2D t =
      load_map(write<unsigned short>("a.tif", OIIO::TypeDesc::UINT16, 2, 1, 1, {65535, 13107}));
  EXPECT_FLOAT_EQ(t.at(0, 0), 1.0f);
  EXPECT_FLOAT_EQ(t.at(1, 0), 0.2f);
  const sim::Map2D e =
      load_map(write<float>("a.exr", OIIO::TypeDesc::FLOAT, 2, 1, 2, {0.25f, 0.5f, 0.75f, 1.0f}));
  ASSERT_EQ(e.channels, 2);
  EXPECT_FLOAT_EQ(e.at(0, 0, 1), 0.5f);
  EXPECT_FLOAT_EQ(e.at(1, 0, 0), 0.75f);
}

TEST_F(MapLoader, MissingNotAnImageAndTruncatedAreIoErrorsNamingTheFile) {
  const std::string missing = (dir / "none.png").string();
  try {
    load_map(missing);
    FAIL();
  } catch (const IoError& e) {
    EXPECT_STREQ(e.what(), ("map '" + missing + "': file does not exist").c_str());
  }
  const std::string text = (dir / "notes.png").string();
  std::ofstream(text) << "hello, not a PNG\n";
  try {
    load_map(text);
    FAIL();
  } catch (const IoError& e) {
    EXPECT_THAT(e.what(), HasSubstr("map '" + text + "': cannot"));
  }
  std::vector<unsigned char> px(256 * 256);
  for (std::size_t k = 0; k < px.size(); ++k) px[k] = static_cast<unsigned char>(k * 7919 % 251);
  // A truncated TIFF (a truncated PNG works as well, but OIIO 2.4's PNG reader leaks its error
  // string when libpng bails out, which the sanitizer build reports).
  const std::string tif = write<unsigned char>("big.tif", OIIO::TypeDesc::UINT8, 256, 256, 1, px);
  std::filesystem::resize_file(tif, std::filesystem::file_size(tif) / 2);
  try {
    load_map(tif);
    FAIL();
  } catch (const IoError& e) {
    EXPECT_THAT(e.what(), HasSubstr("map '" + tif + "'"));
  }
  EXPECT_THROW(load_map(dir.string()), IoError);
}

}  // namespace
}  // namespace rivulet::io
