// The comp's EXR output: windows, channels and metadata read back with OpenEXR, and the STMap
// layer applied to the plate by `oiiotool --st_warp:flip_t=1` reproducing the comp inside drops.
#include "rivulet/comp/comp_exr_writer.h"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfInputFile.h>
#include <OpenEXR/ImfOutputFile.h>
#include <OpenEXR/ImfStandardAttributes.h>
#include <OpenEXR/ImfStringAttribute.h>
#include <gtest/gtest.h>

#include "comp_fixtures.h"
#include "rivulet/comp/refract_optics.h"

namespace rivulet::comp {
namespace {

namespace fs = std::filesystem;
using testing::add_cap;
using testing::glass;
using testing::gradient_plate;

fs::path temp_dir() {
  const fs::path dir =
      fs::temp_directory_path() /
      ("rivulet-comp-exr-" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()));
  fs::create_directories(dir);
  return dir;
}

// A plate with photographic-scale structure: waves of 60 px over the gradient.
io::Plate wavy_plate(int w, int h) {
  io::Plate img = gradient_plate(w, h);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      img.pixel(x, y)[2] = static_cast<float>(0.45 + 0.35 * std::sin(x * 0.1) * std::cos(y * 0.07));
    }
  }
  return img;
}

void write_plain_exr(const std::string& path, const io::Plate& img) {
  Imf::Header header(box_width(img.display_window), box_height(img.display_window));
  header.dataWindow() = Imath::Box2i({img.data_window.min_x, img.data_window.min_y},
                                     {img.data_window.max_x, img.data_window.max_y});
  Imf::FrameBuffer fb;
  const char* names[3] = {"R", "G", "B"};
  const Imath::Box2i dw = header.dataWindow();
  for (int c = 0; c < 3; ++c) {
    header.channels().insert(names[c], Imf::Channel(Imf::FLOAT));
    fb.insert(names[c],
              Imf::Slice::Make(Imf::FLOAT, img.rgba.data() + c, dw, 16,
                               16 * static_cast<std::size_t>(box_width(img.data_window))));
  }
  Imf::OutputFile out(path.c_str(), header);
  out.setFrameBuffer(fb);
  out.writePixels(box_height(img.data_window));
}

// Reads channels `names` of `path` over its data window as floats.
std::vector<std::vector<float>> read_channels(const std::string& path,
                                              const std::vector<std::string>& names,
                                              Imath::Box2i* data_window = nullptr) {
  Imf::InputFile in(path.c_str());
  const Imath::Box2i dw = in.header().dataWindow();
  if (data_window) *data_window = dw;
  const std::size_t w = dw.max.x - dw.min.x + 1, h = dw.max.y - dw.min.y + 1;
  std::vector<std::vector<float>> planes(names.size(), std::vector<float>(w * h));
  Imf::FrameBuffer fb;
  for (std::size_t c = 0; c < names.size(); ++c) {
    fb.insert(names[c],
              Imf::Slice::Make(Imf::FLOAT, planes[c].data(), dw, sizeof(float), sizeof(float) * w));
  }
  in.setFrameBuffer(fb);
  in.readPixels(dw.min.y, dw.max.y);
  return planes;
}

struct Shot {
  io::Plate plate = wavy_plate(400, 200);
  WaterField water{400, 200, 0.4, 0.2};
  PaneGeometry geometry{400, 200, glass(0.4, 0.2), CameraSpec{}};
  LayerSet layers{true, true, true};

  CompResult run() const {
    const RefractOptics optics(OpticsContext{geometry, water, {}});
    LookSettings look;
    look.highlight_intensity = 0;
    look.environment_rgb = {0, 0, 0};
    return composite_frame(plate, water, geometry, optics, look, layers);
  }
};

TEST(CompExrWriter, KeepsWindowsMetadataAndChannels) {
  Shot s;
  s.plate = blank_image({0, 0, 399, 199}, {40, 30, 350, 170});
  std::fill(s.plate.rgba.begin(), s.plate.rgba.end(), 0.5f);
  add_cap(s.water, 0.02, 0.02, 0.01, 60, sim::DropsSide::Far);
  const CompResult r = s.run();
  Imf::Header header;
  Imf::addTimeCode(header, Imf::TimeCode(1, 2, 3, 4));
  header.insert("rivulet/commandLine", Imf::StringAttribute("rivulet comp ..."));
  const std::string path = (temp_dir() / "windows.exr").string();
  write_comp_exr(path, r, s.layers, header, CompExrOptions{});
  Imf::InputFile in(path.c_str());
  const Imath::Box2i dw = in.header().dataWindow(), disp = in.header().displayWindow();
  EXPECT_EQ(disp.min.x, 0);
  EXPECT_EQ(disp.max.x, 399);
  EXPECT_EQ(disp.max.y, 199);
  EXPECT_LE(dw.min.x, 40);
  EXPECT_LE(dw.min.y, 30);
  EXPECT_GE(dw.max.x, 350);
  EXPECT_GE(dw.max.y, 188);  // the drop at the bottom-left, below the plate's data window
  ASSERT_TRUE(Imf::hasTimeCode(in.header()));
  EXPECT_EQ(Imf::timeCode(in.header()).hours(), 1);
  EXPECT_EQ(Imf::timeCode(in.header()).frame(), 4);
  for (const char* c :
       {"R", "G", "B", "A", "drops.R", "drops.A", "trails.A", "stmap.R", "stmap.G"}) {
    EXPECT_NE(in.header().channels().findChannel(c), nullptr) << c;
  }
  EXPECT_EQ(in.header().channels().findChannel("stmap.R")->type, Imf::FLOAT);
}

TEST(CompExrWriter, StmapThroughOiiotoolMatchesTheCompInsideDrops) {
  if (std::system("oiiotool --version > /dev/null 2>&1") != 0) GTEST_SKIP() << "no oiiotool";
  Shot s;
  add_cap(s.water, 0.12, 0.1, 0.03, 60, sim::DropsSide::Far);
  add_cap(s.water, 0.28, 0.08, 0.025, 45, sim::DropsSide::Far);
  const CompResult r = s.run();
  const fs::path dir = temp_dir();
  const std::string comp = (dir / "comp.exr").string(), plate = (dir / "plate.exr").string();
  const std::string st = (dir / "st.exr").string(), warped = (dir / "warped.exr").string();
  CompExrOptions options;
  options.half = false;
  write_comp_exr(comp, r, s.layers, Imf::Header(), options);
  write_plain_exr(plate, s.plate);
  const std::string cmd = "oiiotool " + comp + " --ch stmap.R,stmap.G -o " + st + " && oiiotool " +
                          plate + " " + st + " --st_warp:flip_t=1 -o " + warped;
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  const auto ours = read_channels(comp, {"R", "G", "B", "drops.A"});
  const auto theirs = read_channels(warped, {"R", "G", "B"});
  double diff = 0, mean = 0;
  long n = 0;
  for (std::size_t i = 0; i < ours[3].size(); ++i) {
    if (ours[3][i] < 0.95f) continue;
    for (int c = 0; c < 3; ++c) {
      diff += std::abs(ours[c][i] - theirs[c][i]);
      mean += std::abs(theirs[c][i]);
    }
    ++n;
  }
  ASSERT_GT(n, 1000);
  // Stated tolerance: mean |difference| under 10 % of the mean value inside the drops (the two
  // differ in filtering: ours is a mip lookup over the pixel's footprint, and in the Fresnel
  // losses the STMap cannot carry).
  EXPECT_LT(diff / mean, 0.10);
  std::printf("STMap via oiiotool vs comp inside drops: %.1f %% over %ld pixels\n",
              100 * diff / mean, n);
}

}  // namespace
}  // namespace rivulet::comp
