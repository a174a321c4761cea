// Shared helpers of the plate tests: where ../shared/plates is, and small EXR writers that make
// files with known pixels, views, layers and metadata.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfOutputFile.h>

namespace rivulet::io::testing {

/// ../shared/plates/openexr-images, or "" when it is absent.
inline std::string plates_dir() {
  const std::string dir = std::string(RIVULET_SHARED_DIR) + "/plates/openexr-images";
  return std::filesystem::is_directory(dir) ? dir : std::string();
}

#define RIVULET_REQUIRE_PLATES(dir)                             \
  const std::string dir = ::rivulet::io::testing::plates_dir(); \
  if (dir.empty()) GTEST_SKIP() << "../shared/plates/openexr-images is absent"

/// A fresh folder for one test's files.
inline std::string temp_folder(const std::string& name) {
  const auto dir = std::filesystem::path(::testing::TempDir()) / ("rivulet_io_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

/// Value of channel `c` (0-based among `names`) at pixel (x, y) in the test images.
inline float test_value(int c, int x, int y) {
  return 0.01f * (c + 1) + 0.001f * x + 0.0001f * y;
}

/// Writes a single-part float EXR whose channel `names[c]` holds test_value(c, x, y).
inline void write_test_exr(const std::string& path, Imf::Header header,
                           const std::vector<std::string>& names) {
  const Imath::Box2i dw = header.dataWindow();
  const int w = dw.max.x - dw.min.x + 1, h = dw.max.y - dw.min.y + 1;
  std::vector<std::vector<float>> planes(names.size(), std::vector<float>(std::size_t(w) * h));
  Imf::FrameBuffer fb;
  for (std::size_t c = 0; c < names.size(); ++c) {
    header.channels().insert(names[c], Imf::Channel(Imf::FLOAT));
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x)
        planes[c][std::size_t(y) * w + x] = test_value(int(c), x + dw.min.x, y + dw.min.y);
    fb.insert(names[c],
              Imf::Slice::Make(Imf::FLOAT, planes[c].data(), dw, sizeof(float), sizeof(float) * w));
  }
  Imf::OutputFile out(path.c_str(), header);
  out.setFrameBuffer(fb);
  out.writePixels(h);
}

}  // namespace rivulet::io::testing
