// One frame of the comp on plates and water made in code; its STMap checked with oiiotool.
#include "rivulet/comp/compositor.h"

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfInputFile.h>
#include <OpenEXR/ImfOutputFile.h>
#include <gtest/gtest.h>
#include <oneapi/tbb/task_arena.h>

#include "comp/comp_fixtures.h"
#include "rivulet/comp/optics/optics.h"
#include "rivulet/comp/optics/refract_optics.h"
#include "rivulet/io/comp_exr_writer.h"

namespace rivulet::comp {
namespace {

using testing::add_cap;
using testing::glass;
using testing::gradient_plate;

struct Frame {
  io::Plate plate = gradient_plate(400, 200);
  WaterField water{400, 200, 0.4, 0.2};
  PaneGeometry geometry{400, 200, glass(0.4, 0.2), CameraSpec{}};
  LookSettings look;
  LayerSet layers;

  CompResult run() const {
    const RefractOptics optics(OpticsContext{geometry, water, {}});
    return composite_frame(plate, water, geometry, optics, look, layers);
  }
};

TEST(Compositor, DryPaneGivesThePlateBack) {
  Frame f;
  f.plate = blank_image({0, 0, 399, 199}, {50, 20, 300, 150});
  for (std::size_t i = 0; i < f.plate.rgba.size(); ++i) f.plate.rgba[i] = 0.001f * (i % 977);
  f.layers = {true, true, true};
  const CompResult r = f.run();
  EXPECT_EQ(r.beauty.data_window, f.plate.data_window);
  EXPECT_EQ(r.beauty.display_window, f.plate.display_window);
  EXPECT_EQ(0, std::memcmp(r.beauty.rgba.data(), f.plate.rgba.data(),
                           f.plate.rgba.size() * sizeof(float)));
  for (float v : r.drops.rgba) ASSERT_EQ(v, 0.0f);
  EXPECT_EQ(r.wet_pixels, 0);
  // STMap identity, Nuke's convention: s, t of the pixel centre from the bottom-left.
  EXPECT_FLOAT_EQ(r.stmap[0], 50.5f / 400);
  EXPECT_FLOAT_EQ(r.stmap[1], 1.0f - 20.5f / 200);
}

TEST(Compositor, GradientIsInvertedInsideAHemisphere) {
  Frame f;
  add_cap(f.water, 0.2, 0.1, 0.02, 90, sim::DropsSide::Far);  // 20 px radius
  const CompResult r = f.run();
  // Red rises with x on the plate; through the drop it falls with x near the axis.
  const int y = 100;
  for (int x = 194; x <= 205; ++x) {
    EXPECT_LT(r.beauty.pixel(x + 1, y)[0], r.beauty.pixel(x, y)[0]) << x;
  }
  EXPECT_LT(r.beauty.pixel(190, y)[0], r.beauty.pixel(190, 200 - y)[0] + 1.0f);
  // Outside it the plate is untouched.
  EXPECT_EQ(r.beauty.pixel(100, y)[0], f.plate.pixel(100, y)[0]);
  // Green (rising downwards) falls downwards through the drop.
  EXPECT_LT(r.beauty.pixel(200, 104)[1], r.beauty.pixel(200, 96)[1]);
}

TEST(Compositor, RimsAreDarkAndLayersCarryCoverage) {
  Frame f;
  add_cap(f.water, 0.2, 0.1, 0.02, 90, sim::DropsSide::Far);
  f.layers = {true, true, true};
  const CompResult r = f.run();
  // Near the rim (total internal reflection) the drop shows only the dim environment.
  EXPECT_LT(r.beauty.pixel(217, 100)[0], 0.1f);
  EXPECT_FLOAT_EQ(r.drops.pixel(200, 100)[3], 1.0f);
  EXPECT_FLOAT_EQ(r.drops.pixel(100, 100)[3], 0.0f);
  EXPECT_FLOAT_EQ(r.trails.pixel(200, 100)[3], 0.0f);
  // Premultiplied drops layer over the plate rebuilds the beauty.
  for (const int x : {190, 200, 210, 100}) {
    const float* d = r.drops.pixel(x, 100);
    const float* p = f.plate.pixel(x, 100);
    EXPECT_NEAR(d[0] + (1 - d[3]) * p[0], r.beauty.pixel(x, 100)[0], 1e-6) << x;
  }
  EXPECT_GT(r.wet_pixels, 1000);
}

TEST(Compositor, BeautyStaysOpaqueOverAnOpaquePlate) {
  // Drops and film by the frame's edges see (and blur in) pixels beyond the plate; water on
  // glass in front of an opaque plate is still opaque.
  Frame f;
  add_cap(f.water, 0.012, 0.1, 0.02, 90, sim::DropsSide::Far);
  add_cap(f.water, 0.2, 0.01, 0.015, 70, sim::DropsSide::Far);
  add_cap(f.water, 0.3, 0.1, 0.02, 60, sim::DropsSide::Far);
  for (int i = 0; i < 400; ++i) f.water.wetness[f.water.index(i, 198)] = 1.0f;
  f.layers.drops = true;
  const CompResult r = f.run();
  long inside = 0;
  for (int y = 0; y < 200; ++y) {
    for (int x = 0; x < 400; ++x) {
      if (r.drops.pixel(x, y)[3] > 0) ++inside;
      ASSERT_FLOAT_EQ(r.beauty.pixel(x, y)[3], 1.0f) << x << "," << y;
    }
  }
  EXPECT_GT(inside, 2000);
  // With defocus too.
  f.geometry = PaneGeometry(400, 200, glass(0.4, 0.2), CameraSpec{35, 36, 2.8, std::nullopt});
  const CompResult soft = f.run();
  for (std::size_t i = 3; i < soft.beauty.rgba.size(); i += 4) {
    ASSERT_FLOAT_EQ(soft.beauty.rgba[i], 1.0f) << i / 4;
  }
}

TEST(Compositor, UniformEnvironmentAddsFresnelAtNormalIncidence) {
  // A flat film of water 1 mm thick on the far face under the frame's centre: the camera ray
  // meets it square on, so the environment E comes back with R0 = ((n1 - n2) / (n1 + n2))^2.
  Frame dark;
  for (int j = 90; j < 110; ++j) {
    for (int i = 190; i < 210; ++i) {
      WaterTexel t;
      t.coverage = 1;
      t.thickness_m = 1e-3f;
      t.nx = t.ny = 0;
      t.nz = -1;
      dark.water.set(i, j, t);
    }
  }
  dark.look.environment = std::make_shared<const EnvironmentMap>(std::array<float, 3>{0, 0, 0});
  Frame lit = dark;
  const float e = 2.0f;
  lit.look.environment = std::make_shared<const EnvironmentMap>(std::array<float, 3>{e, e, e});
  const CompResult a = dark.run(), b = lit.run();
  const double r0 = std::pow((kIorWater - kIorAir) / (kIorWater + kIorAir), 2);
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(b.beauty.pixel(200, 100)[k] - a.beauty.pixel(200, 100)[k], r0 * e, 1e-5) << k;
  }
  // Where the glass is dry the environment adds nothing.
  EXPECT_EQ(b.beauty.pixel(100, 100)[0], a.beauty.pixel(100, 100)[0]);
}

TEST(Compositor, NoNaNOrInfFromDegenerateWater) {
  Frame f;
  for (int j = 0; j < 200; ++j) {
    for (int i = 0; i < 400; ++i) {
      WaterTexel t;
      t.coverage = ((i * 7 + j * 3) % 5) / 4.0f;
      t.thickness_m = ((i + j) % 3) * 1e-3f;
      t.nx = static_cast<float>(std::sin(i * 0.7));
      t.ny = static_cast<float>(std::cos(j * 1.3));
      t.nz = (i % 11 == 0) ? 0.0f : -0.2f;
      t.wetness = (j % 4) / 3.0f;
      f.water.set(i, j, t);
    }
  }
  f.look.fog = 0.5;
  f.layers = {true, true, true};
  const CompResult r = f.run();
  for (float v : r.beauty.rgba) ASSERT_TRUE(std::isfinite(v));
  for (float v : r.stmap) ASSERT_TRUE(std::isfinite(v));
}

TEST(Compositor, SameBitsWhateverTheThreadCount) {
  Frame f;
  add_cap(f.water, 0.1, 0.1, 0.01, 70, sim::DropsSide::Far);
  add_cap(f.water, 0.3, 0.05, 0.015, 90, sim::DropsSide::Far);
  for (int i = 0; i < 400; ++i) f.water.wetness[f.water.index(i, 150)] = 0.8f;
  f.layers = {true, true, true};
  CompResult one, many;
  tbb::task_arena(1).execute([&] { one = f.run(); });
  tbb::task_arena(4).execute([&] { many = f.run(); });
  ASSERT_EQ(one.beauty.rgba.size(), many.beauty.rgba.size());
  EXPECT_EQ(0, std::memcmp(one.beauty.rgba.data(), many.beauty.rgba.data(),
                           one.beauty.rgba.size() * sizeof(float)));
  EXPECT_EQ(0, std::memcmp(one.stmap.data(), many.stmap.data(), one.stmap.size() * 4));
}

TEST(Compositor, DataWindowGrowsToHoldTheDrops) {
  Frame f;
  f.plate = blank_image({0, 0, 399, 199}, {100, 50, 300, 150});
  add_cap(f.water, 0.03, 0.03, 0.01, 60, sim::DropsSide::Far);  // bottom-left, off the plate
  const CompResult r = f.run();
  EXPECT_TRUE(contains(r.beauty.data_window, f.plate.data_window));
  EXPECT_LE(r.beauty.data_window.min_x, 20);
  EXPECT_GE(r.beauty.data_window.max_y, 180);
}

TEST(Compositor, FogIsClearedByWater) {
  Frame f;
  add_cap(f.water, 0.2, 0.1, 0.02, 40, sim::DropsSide::Far);
  f.look.fog = 0.8;
  const CompResult r = f.run();
  // Fog pulls the red gradient towards its blurred mean (0.5): the left edge brightens...
  EXPECT_GT(r.beauty.pixel(40, 100)[0], f.plate.pixel(40, 100)[0] + 0.15f);
  // ... but the drop's centre is clear: it sees the plate through a nearly flat cap.
  EXPECT_NEAR(r.beauty.pixel(200, 100)[0], f.plate.pixel(200, 100)[0], 0.05f);
}

TEST(Compositor, DefocusSpreadsTheDropsAndKeepsTheirAlpha) {
  Frame f;
  add_cap(f.water, 0.2, 0.1, 0.01, 60, sim::DropsSide::Far);
  f.layers.drops = true;
  const CompResult sharp = f.run();
  f.geometry = PaneGeometry(400, 200, glass(0.4, 0.2), CameraSpec{35, 36, 2.8, std::nullopt});
  const CompResult soft = f.run();
  EXPECT_GT(soft.coc_px, 5.0);
  double a0 = 0, a1 = 0;
  for (std::size_t i = 3; i < sharp.drops.rgba.size(); i += 4) a0 += sharp.drops.rgba[i];
  for (std::size_t i = 3; i < soft.drops.rgba.size(); i += 4) a1 += soft.drops.rgba[i];
  EXPECT_NEAR(a1, a0, a0 * 0.01);
  EXPECT_EQ(sharp.drops.pixel(200, 100 - 14)[3], 0.0f);
  EXPECT_GT(soft.drops.pixel(200, 100 - 14)[3], 0.0f);
}

TEST(Compositor, TintAbsorbsWithThickness) {
  Frame f;
  add_cap(f.water, 0.2, 0.1, 0.02, 30, sim::DropsSide::Far);
  f.look.tint = std::array<float, 3>{1.0f, 0.2f, 0.2f};
  const CompResult tinted = f.run();
  f.look.tint.reset();
  const CompResult clear = f.run();
  EXPECT_NEAR(tinted.beauty.pixel(200, 100)[0], clear.beauty.pixel(200, 100)[0], 1e-6);
  EXPECT_LT(tinted.beauty.pixel(200, 100)[2], 0.5f * clear.beauty.pixel(200, 100)[2]);
}

// The STMap layer applied to the plate by `oiiotool --st_warp:flip_t=1` reproduces the comp
// inside the drops (the layer is written through io's comp writer, the plate with OpenEXR).
namespace fs = std::filesystem;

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

struct StmapShot {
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

TEST(Compositor, StmapThroughOiiotoolMatchesTheCompInsideDrops) {
  if (std::system("oiiotool --version > /dev/null 2>&1") != 0) GTEST_SKIP() << "no oiiotool";
  StmapShot s;
  add_cap(s.water, 0.12, 0.1, 0.03, 60, sim::DropsSide::Far);
  add_cap(s.water, 0.28, 0.08, 0.025, 45, sim::DropsSide::Far);
  const CompResult r = s.run();
  const fs::path dir = temp_dir();
  const std::string comp = (dir / "comp.exr").string(), plate = (dir / "plate.exr").string();
  const std::string st = (dir / "st.exr").string(), warped = (dir / "warped.exr").string();
  io::CompExrOptions options;
  options.half = false;
  io::write_comp_exr(comp, {&r.beauty, &r.drops, &r.trails, &r.stmap}, {}, options);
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
