// `rivulet comp` end to end as a library call, on AOVs rasterised from drops and plates written
// in code (and OpenEXR's Beachball and CandleGlass when ../shared/plates is there): an empty pane
// gives the plate back, a frame alone equals the same frame of a sequence bit for bit with
// trails, windows and timecode are kept, premultiplied edges survive, errors name both ranges.
#include "rivulet/comp/comp_job.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfInputFile.h>
#include <OpenEXR/ImfOutputFile.h>
#include <OpenEXR/ImfStandardAttributes.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "error_text.h"
#include "rivulet/core/error.h"
#include "rivulet/core/output_check.h"
#include "rivulet/field/aov_frame.h"
#include "rivulet/field/height_field.h"
#include "rivulet/io/aov_reader.h"
#include "rivulet/io/aov_writer.h"
#include "rivulet/io/vdb_writer.h"

namespace rivulet::comp {
namespace {

namespace fs = std::filesystem;

constexpr double kPaneW = 0.2, kPaneH = 0.1;
constexpr int kW = 320, kH = 160;

class CompJobTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ =
        fs::temp_directory_path() /
        ("rivulet-comp-job-" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
         "-" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string path(const std::string& name) const { return (dir_ / name).string(); }

  // AOVs of frames first..last: one drop sliding down 4 mm a frame (none when `dry`).
  void write_aovs(const std::string& pattern, int first, int last, bool dry = false,
                  const std::string& vdb_pattern = "") {
    for (int f = first; f <= last; ++f) {
      std::vector<sim::Droplet> drops;
      if (!dry) {
        sim::Droplet d;
        d.id = 1;
        d.x_m = 0.1;
        d.y_m = 0.07 - 0.004 * f;
        d.volume_m3 = 20e-9;
        d.contact_angle_rad = 80.0 * M_PI / 180.0;
        drops.push_back(d);
        sim::Droplet e = d;
        e.id = 2;
        e.x_m = 0.05;
        e.y_m = 0.05;
        e.volume_m3 = 8e-9;
        drops.push_back(e);
      }
      const field::HeightField hf(drops, nullptr);
      field::RasterSpec raster{kW, kH, kPaneW, kPaneH};
      const field::AovFrame frame = field::rasterise_aovs(hf, nullptr, raster, {});
      io::AovHeader header;
      header.frame = f;
      header.pane_width_m = kPaneW;
      header.pane_height_m = kPaneH;
      header.glass_thickness_m = 0.005;
      io::write_aov_exr(expand(pattern, f), frame, header);
      if (!vdb_pattern.empty()) io::write_vdb(expand(vdb_pattern, f), hf, header);
    }
  }

  // Plate frames with a gradient, a data window inside the display window, and a timecode.
  void write_plates(const std::string& pattern, int first, int last) {
    for (int f = first; f <= last; ++f) {
      Imf::Header header(kW, kH);
      header.dataWindow() = Imath::Box2i({10, 5}, {kW - 21, kH - 11});
      Imf::addTimeCode(header, Imf::TimeCode(10, 0, 0, f));
      const int w = kW - 30, h = kH - 15;
      std::vector<float> rgba(static_cast<std::size_t>(w) * h * 4);
      for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
          float* p = &rgba[(static_cast<std::size_t>(y) * w + x) * 4];
          p[0] = 0.05f + 0.9f * x / w;
          p[1] = 0.05f + 0.5f * y / h + 0.01f * f;
          p[2] = 0.3f + 0.2f * std::sin(x * 0.2f);
          p[3] = 1.0f;
        }
      }
      Imf::FrameBuffer fb;
      const char* names[4] = {"R", "G", "B", "A"};
      for (int c = 0; c < 4; ++c) {
        header.channels().insert(names[c], Imf::Channel(Imf::HALF));
      }
      std::vector<std::vector<Imath::half>> halves(4, std::vector<Imath::half>(rgba.size() / 4));
      for (std::size_t i = 0; i < rgba.size() / 4; ++i) {
        for (int c = 0; c < 4; ++c) halves[c][i] = Imath::half(rgba[i * 4 + c]);
      }
      for (int c = 0; c < 4; ++c) {
        fb.insert(names[c], Imf::Slice::Make(Imf::HALF, halves[c].data(), header.dataWindow(),
                                             sizeof(Imath::half), sizeof(Imath::half) * w));
      }
      Imf::OutputFile out(expand(pattern, f).c_str(), header);
      out.setFrameBuffer(fb);
      out.writePixels(h);
    }
  }

  static std::string expand(const std::string& pattern, int f) {
    const std::size_t at = pattern.find("####");
    char digits[16];
    std::snprintf(digits, sizeof digits, "%04d", f);
    return pattern.substr(0, at) + digits + pattern.substr(at + 4);
  }

  CompJob job(const std::string& aov, const std::string& out, const std::string& frames) {
    CompJob j;
    j.plate = path("plate.####.exr");
    j.plate_colorspace = "ACEScg";
    j.aov = aov;
    j.out = out;
    j.frames = frames;
    j.out_color.colorspace = "ACEScg";
    j.trails = {3, 0.3};
    j.layers = {true, true, true};
    j.ocio = std::string(RIVULET_SOURCE_DIR) + "/config/ocio/config.ocio";
    return j;
  }

  fs::path dir_;
};

struct Channels {
  Imath::Box2i data, display;
  std::vector<std::string> names;
  std::vector<std::vector<float>> planes;
  bool has_timecode = false;
  int timecode_frame = -1;
};

Channels read_all(const std::string& path) {
  Imf::InputFile in(path.c_str());
  Channels c;
  c.data = in.header().dataWindow();
  c.display = in.header().displayWindow();
  c.has_timecode = Imf::hasTimeCode(in.header());
  if (c.has_timecode) c.timecode_frame = Imf::timeCode(in.header()).frame();
  const std::size_t w = c.data.max.x - c.data.min.x + 1, h = c.data.max.y - c.data.min.y + 1;
  Imf::FrameBuffer fb;
  for (auto it = in.header().channels().begin(); it != in.header().channels().end(); ++it) {
    c.names.push_back(it.name());
  }
  c.planes.assign(c.names.size(), std::vector<float>(w * h));
  for (std::size_t i = 0; i < c.names.size(); ++i) {
    fb.insert(c.names[i], Imf::Slice::Make(Imf::FLOAT, c.planes[i].data(), c.data, sizeof(float),
                                           sizeof(float) * w));
  }
  in.setFrameBuffer(fb);
  in.readPixels(c.data.min.y, c.data.max.y);
  return c;
}

TEST_F(CompJobTest, FrameAloneEqualsTheSequenceBitForBit) {
  write_plates(path("plate.####.exr"), 1, 5);
  write_aovs(path("a.####.exr"), 1, 5);
  run_comp_job(job(path("a.####.exr"), path("seq/o.####.exr"), "1-5"));
  run_comp_job(job(path("a.####.exr"), path("alone/o.####.exr"), "4"));
  const Channels a = read_all(path("seq/o.0004.exr")), b = read_all(path("alone/o.0004.exr"));
  ASSERT_EQ(a.names, b.names);
  for (std::size_t i = 0; i < a.planes.size(); ++i) {
    EXPECT_EQ(0, std::memcmp(a.planes[i].data(), b.planes[i].data(), a.planes[i].size() * 4))
        << a.names[i];
  }
  // The trails are there: frame 4 carries some of frame 3's drop.
  const auto trails_a = std::find(a.names.begin(), a.names.end(), "trails.A") - a.names.begin();
  float most = 0;
  for (float v : a.planes[static_cast<std::size_t>(trails_a)]) most = std::max(most, v);
  EXPECT_GT(most, 0.1f);
}

// Raytrace reads each frame's level set ahead, beside other work: a sequence must still give
// every frame exactly as it comes alone, and a damaged VDB must be named with its frame after
// the frames before it are written.
TEST_F(CompJobTest, RaytraceFrameAloneEqualsTheSequenceBitForBit) {
  write_plates(path("plate.####.exr"), 1, 3);
  write_aovs(path("a.####.exr"), 1, 3, false, path("d.####.vdb"));
  CompJob seq = job(path("a.####.exr"), path("seq/o.####.exr"), "1-3");
  seq.mode = CompMode::Raytrace;
  seq.vdb = path("d.####.vdb");
  CompJob alone = seq;
  alone.out = path("alone/o.####.exr");
  alone.frames = "2";
  const auto reports = run_comp_job(seq);
  ASSERT_EQ(reports.size(), 3u);
  EXPECT_GT(reports[1].triangles, 100u);
  run_comp_job(alone);
  const Channels a = read_all(path("seq/o.0002.exr")), b = read_all(path("alone/o.0002.exr"));
  ASSERT_EQ(a.names, b.names);
  for (std::size_t i = 0; i < a.planes.size(); ++i) {
    EXPECT_EQ(0, std::memcmp(a.planes[i].data(), b.planes[i].data(), a.planes[i].size() * 4))
        << a.names[i];
  }
}

TEST_F(CompJobTest, RaytraceDamagedVdbIsNamedWithItsFrame) {
  write_plates(path("plate.####.exr"), 1, 2);
  write_aovs(path("a.####.exr"), 1, 2, false, path("d.####.vdb"));
  {
    const std::string v2 = expand(path("d.####.vdb"), 2);
    const auto size = fs::file_size(v2);
    fs::resize_file(v2, size / 2);
  }
  CompJob j = job(path("a.####.exr"), path("o.####.exr"), "1-2");
  j.mode = CompMode::Raytrace;
  j.vdb = path("d.####.vdb");
  try {
    run_comp_job(j);
    FAIL() << "a truncated VDB was accepted";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("frame 2"));
    EXPECT_THAT(e.what(), ::testing::HasSubstr("d.0002.vdb"));
  }
  EXPECT_TRUE(fs::exists(path("o.0001.exr")));  // the frame before is written
  EXPECT_FALSE(fs::exists(path("o.0002.exr")));
}

TEST_F(CompJobTest, EmptyPaneGivesThePlateAndKeepsWindowsAndTimecode) {
  write_plates(path("plate.####.exr"), 1, 2);
  write_aovs(path("dry.####.exr"), 1, 2, true);
  run_comp_job(job(path("dry.####.exr"), path("o.####.exr"), "2"));
  const Channels o = read_all(path("o.0002.exr")), p = read_all(path("plate.0002.exr"));
  EXPECT_EQ(o.display, p.display);
  EXPECT_EQ(o.data, p.data);
  EXPECT_TRUE(o.has_timecode);
  EXPECT_EQ(o.timecode_frame, 2);
  for (const char* c : {"R", "G", "B", "A"}) {
    const auto i = std::find(o.names.begin(), o.names.end(), c) - o.names.begin();
    const auto j = std::find(p.names.begin(), p.names.end(), c) - p.names.begin();
    for (std::size_t k = 0; k < p.planes[static_cast<std::size_t>(j)].size(); ++k) {
      ASSERT_NEAR(o.planes[static_cast<std::size_t>(i)][k],
                  p.planes[static_cast<std::size_t>(j)][k], 1e-4)
          << c;
    }
  }
}

TEST_F(CompJobTest, DropsGrowTheDataWindowAndStayFinite) {
  write_plates(path("plate.####.exr"), 1, 1);
  write_aovs(path("a.####.exr"), 1, 1);
  CompJob j = job(path("a.####.exr"), path("o.####.exr"), "1");
  j.plate_colorspace = "ARRI LogC3 (EI800)";
  j.fstop = 2.8;
  j.look.fog = 0.3;
  run_comp_job(j);
  const Channels o = read_all(path("o.0001.exr"));
  EXPECT_EQ(o.data, o.display);  // fog covers the whole frame
  for (const auto& plane : o.planes) {
    for (float v : plane) ASSERT_TRUE(std::isfinite(v));
  }
}

// The value of channel `name` at absolute pixel (x, y), or NaN outside the data window.
float value_at(const Channels& c, const std::string& name, int x, int y) {
  const auto i = std::find(c.names.begin(), c.names.end(), name) - c.names.begin();
  if (static_cast<std::size_t>(i) >= c.names.size() || x < c.data.min.x || y < c.data.min.y ||
      x > c.data.max.x || y > c.data.max.y) {
    return std::nanf("");
  }
  const int w = c.data.max.x - c.data.min.x + 1;
  return c.planes[static_cast<std::size_t>(i)]
                 [static_cast<std::size_t>(y - c.data.min.y) * w + (x - c.data.min.x)];
}

TEST_F(CompJobTest, FullFrameCornerPinGivesTheSameComp) {
  write_plates(path("plate.####.exr"), 1, 2);
  write_aovs(path("a.####.exr"), 1, 2);
  CompJob plain = job(path("a.####.exr"), path("plain/o.####.exr"), "2");
  plain.out_half = false;
  run_comp_job(plain);
  std::ofstream(path("pin.txt")) << "frame blx bly brx bry trx try tlx tly\n"
                                 << "1 0 0 320 0 320 160 0 160\n2 0 0 320 0 320 160 0 160\n";
  CompJob pinned = plain;
  pinned.out = path("pinned/o.####.exr");
  pinned.corner_pin = path("pin.txt");
  run_comp_job(pinned);
  const Channels a = read_all(path("plain/o.0002.exr")), b = read_all(path("pinned/o.0002.exr"));
  ASSERT_EQ(a.names, b.names);
  ASSERT_EQ(a.data, b.data);
  for (std::size_t i = 0; i < a.planes.size(); ++i) {
    for (std::size_t k = 0; k < a.planes[i].size(); ++k) {
      ASSERT_NEAR(a.planes[i][k], b.planes[i][k], 1e-4) << a.names[i] << " at " << k;
    }
  }
}

TEST_F(CompJobTest, CornerPinPutsTheRefractionWhereTheHomographySays) {
  write_plates(path("plate.####.exr"), 1, 1);
  write_aovs(path("a.####.exr"), 1, 1);
  CompJob plain = job(path("a.####.exr"), path("plain/o.####.exr"), "1");
  plain.out_half = false;
  plain.trails = {1, 0.07};
  run_comp_job(plain);
  // The pane on the bottom-left third of the frame (Nuke corners, y up): plate pixel (x, y) is
  // pane-frame pixel (3x + 1, 3y + 1 - 2 * 160) centre for centre, and a pane-frame landing point
  // (sx, sy) lands on the plate at (sx / 3, sy / 3 + 2 * 160 / 3): s' = s / 3, t' = t / 3.
  std::ofstream(path("pin.txt")) << "1 0 0 " << kW / 3.0 << " 0 " << kW / 3.0 << " " << kH / 3.0
                                 << " 0 " << kH / 3.0 << "\n";
  CompJob pinned = plain;
  pinned.out = path("pinned/o.####.exr");
  pinned.corner_pin = path("pin.txt");
  run_comp_job(pinned);
  const Channels a = read_all(path("plain/o.0001.exr")), b = read_all(path("pinned/o.0001.exr"));
  long compared = 0;
  for (int y = 2 * kH / 3; y < kH; ++y) {
    for (int x = 0; x < kW / 3; ++x) {
      const int vx = 3 * x + 1, vy = 3 * y + 1 - 2 * kH;
      // The same coverage at the same pane point: the STMap is written where it is >= 0.5.
      if (!(value_at(a, "drops.A", vx, vy) >= 0.5f)) continue;
      const float s = value_at(a, "stmap.R", vx, vy), t = value_at(a, "stmap.G", vx, vy);
      if (s < 0) continue;  // the dark rim
      ASSERT_NEAR(value_at(b, "stmap.R", x, y), s / 3, 1e-4) << x << "," << y;
      ASSERT_NEAR(value_at(b, "stmap.G", x, y), t / 3, 1e-4) << x << "," << y;
      ++compared;
    }
  }
  EXPECT_GE(compared, 4);  // the drops are a few pane-frame pixels across: every 3rd one
  // Outside the pinned window the plate is untouched.
  EXPECT_FLOAT_EQ(value_at(b, "drops.A", kW / 2, kH / 4), 0.0f);
}

TEST_F(CompJobTest, CornerPinMissingFrameIsNamedBeforeRendering) {
  write_plates(path("plate.####.exr"), 1, 3);
  write_aovs(path("a.####.exr"), 1, 3);
  std::ofstream(path("pin.txt")) << "1 0 0 320 0 320 160 0 160\n3 0 0 320 0 320 160 0 160\n";
  CompJob j = job(path("a.####.exr"), path("o.####.exr"), "1-3");
  j.corner_pin = path("pin.txt");
  EXPECT_THAT([&] { plan_comp_job(j); },
              ::testing::ThrowsMessage<FrameError>(::testing::AllOf(
                  ::testing::HasSubstr(path("pin.txt")), ::testing::HasSubstr("frame 2"))));
}

TEST_F(CompJobTest, FrameRangeMismatchNamesBoth) {
  write_plates(path("plate.####.exr"), 1, 3);
  write_aovs(path("a.####.exr"), 2, 5);
  EXPECT_THAT([&] { plan_comp_job(job(path("a.####.exr"), path("o.####.exr"), "1-5")); },
              ::testing::ThrowsMessage<FrameError>(::testing::AllOf(
                  ::testing::HasSubstr("plate '" + path("plate.####.exr") + "' has frames 1-3"),
                  ::testing::HasSubstr("AOVs '" + path("a.####.exr") + "' have frames 2-5"))));
}

TEST_F(CompJobTest, MissingAovFrameIsNamed) {
  write_plates(path("plate.####.exr"), 1, 5);
  write_aovs(path("a.####.exr"), 1, 5);
  fs::remove(path("a.0003.exr"));
  EXPECT_THAT([&] { plan_comp_job(job(path("a.####.exr"), path("o.####.exr"), "1-5")); },
              ::testing::ThrowsMessage<FrameError>(
                  ::testing::HasSubstr("AOV frame 3 is missing: '" + path("a.0003.exr") + "'")));
  // Frame 4 alone needs frame 3 for its trails.
  EXPECT_THAT([&] { plan_comp_job(job(path("a.####.exr"), path("o.####.exr"), "4")); },
              ::testing::ThrowsMessage<FrameError>(
                  ::testing::HasSubstr("AOV frame 3 (for the trails of frame 4) is missing")));
}

TEST_F(CompJobTest, HeaderValuesGivenOnTheCommandLineMustMatch) {
  write_plates(path("plate.####.exr"), 1, 1);
  write_aovs(path("a.####.exr"), 1, 1);
  CompJob j = job(path("a.####.exr"), path("o.####.exr"), "1");
  j.glass_thickness_mm = 4;
  EXPECT_THAT([&] { run_comp_job(j); },
              ::testing::ThrowsMessage<ValueError>(::testing::HasSubstr(
                  "--glass-thickness-mm 4 differs from '" + path("a.0001.exr") + "'")));
  j.glass_thickness_mm.reset();
  j.drops_side = "near";
  EXPECT_THAT([&] { run_comp_job(j); }, ::testing::ThrowsMessage<ValueError>(
                                            ::testing::HasSubstr("rivulet/dropsSide = far")));
}

TEST_F(CompJobTest, AovsOfAnotherPaneMidRunAreNamed) {
  write_plates(path("plate.####.exr"), 1, 3);
  write_aovs(path("a.####.exr"), 1, 3);
  io::AovImage third = io::read_aov_exr(path("a.0003.exr"));
  third.header.pane_width_m *= 2;
  third.header.pane_height_m *= 2;
  io::write_aov_exr(path("a.0003.exr"), third.frame, third.header);
  EXPECT_THAT([&] { run_comp_job(job(path("a.####.exr"), path("o.####.exr"), "1-3")); },
              ::testing::ThrowsMessage<ValueError>(
                  ::testing::HasSubstr("AOV '" + path("a.0003.exr") + "': rivulet/paneSize")));
}

TEST_F(CompJobTest, ContradictoryOrSilentOptionsAreRefused) {
  const std::string aov = path("a.####.exr"), out = path("o.####.exr");
  CompJob j = job(aov, out, "1");
  j.out_color.view = "ACES 1.0 - SDR Video";
  EXPECT_EQ(test::error_text<UsageError>([&] { plan_comp_job(j); }), "--view needs --display");
  j.out_color.display = "sRGB";
  j.out_color.colorspace = "ACEScg";
  EXPECT_EQ(test::error_text<UsageError>([&] { plan_comp_job(j); }),
            "--display/--view and --out-colorspace both choose the output's colours: give one");
  j = job(aov, out, "1");
  j.look.fog = std::nan("");
  EXPECT_EQ(test::error_text<UsageError>([&] { plan_comp_job(j); }),
            "--fog nan: expected a density from 0 to 1");
  EXPECT_EQ(test::error_text<FrameError>([&] { plan_comp_job(job(aov, out, "1,1,2,1")); }),
            "--frames '1,1,2,1' names frame 1 more than once (each frame is rendered once)");
}

TEST_F(CompJobTest, OutputNamingAnInputIsRefused) {
  write_plates(path("plate.####.exr"), 1, 1);
  write_aovs(path("a.####.exr"), 1, 1);
  EXPECT_EQ(test::error_text<core::OutputError>(
                [&] { plan_comp_job(job(path("a.####.exr"), path("a.####.exr"), "1")); }),
            "--out '" + path("a.0001.exr") + "' would overwrite the input '" + path("a.0001.exr") +
                "' (--aov)");
}

TEST_F(CompJobTest, JsonNamingAnInputIsRefusedBeforeWork) {
  write_plates(path("plate.####.exr"), 1, 1);
  write_aovs(path("a.####.exr"), 1, 1);
  std::ofstream(path("pin.txt")) << "1 0 0 320 0 320 160 0 160\n";
  CompJob j = job(path("a.####.exr"), path("o.####.exr"), "1");
  j.corner_pin = path("pin.txt");
  j.json = path("pin.txt");
  EXPECT_EQ(test::error_text<core::OutputError>([&] { plan_comp_job(j); }),
            "--json '" + path("pin.txt") + "' would overwrite the input '" + path("pin.txt") +
                "' (--corner-pin)");
}

TEST_F(CompJobTest, ADamagedEnvIsNamedAsTheEnvNotAPlate) {
  write_plates(path("plate.####.exr"), 1, 1);
  write_aovs(path("a.####.exr"), 1, 1);
  std::ofstream(path("env.exr")) << "not an image";
  CompJob j = job(path("a.####.exr"), path("o.####.exr"), "1");
  j.env = path("env.exr");
  const std::string message = test::error_text<IoError>([&] { run_comp_job(j); });
  EXPECT_EQ(message.rfind("--env image '" + path("env.exr") + "'", 0), 0u) << message;
}

TEST_F(CompJobTest, CandleGlassKeepsItsPremultipliedEdges) {
  const std::string candle =
      std::string(RIVULET_SHARED_DIR) + "/plates/openexr-images/ScanLines/CandleGlass.exr";
  if (!fs::exists(candle)) GTEST_SKIP() << "no " << candle;
  const Channels plate = read_all(candle);
  const int w = plate.display.max.x - plate.display.min.x + 1;
  const int h = plate.display.max.y - plate.display.min.y + 1;
  // Dry AOVs of the plate's aspect.
  for (int f = 1; f <= 1; ++f) {
    const field::HeightField hf({}, nullptr);
    const double pw = 0.3, ph = pw * h / w;
    const field::AovFrame frame = field::rasterise_aovs(hf, nullptr, {w / 4, h / 4, pw, ph}, {});
    io::AovHeader header;
    header.pane_width_m = pw;
    header.pane_height_m = ph;
    header.glass_thickness_m = 0.005;
    io::write_aov_exr(path("dry.0001.exr"), frame, header);
  }
  CompJob j = job(path("dry.####.exr"), path("o.####.exr"), "1");
  j.plate = candle;
  j.plate_colorspace = "ACEScg";
  j.out_color.colorspace = "ARRI LogC3 (EI800)";  // a non-linear round trip: un/premultiplied
  run_comp_job(j);
  j.out = path("back.####.exr");
  const Channels o = read_all(path("o.0001.exr"));
  const auto find = [](const Channels& c, const char* n) {
    return static_cast<std::size_t>(std::find(c.names.begin(), c.names.end(), n) - c.names.begin());
  };
  ASSERT_EQ(o.data, plate.data);
  // Where A == 0 and RGB != 0 (the glow around the candle) the colour survives: it is not
  // divided by zero, nor zeroed.
  long kept = 0, zero_alpha_lit = 0;
  for (std::size_t k = 0; k < plate.planes[find(plate, "A")].size(); ++k) {
    if (plate.planes[find(plate, "A")][k] == 0 && plate.planes[find(plate, "R")][k] > 0.01f) {
      ++zero_alpha_lit;
      if (o.planes[find(o, "R")][k] > 0 && std::isfinite(o.planes[find(o, "R")][k])) ++kept;
      ASSERT_EQ(o.planes[find(o, "A")][k], 0.0f);
    }
  }
  ASSERT_GT(zero_alpha_lit, 100);
  EXPECT_EQ(kept, zero_alpha_lit);
}

}  // namespace
}  // namespace rivulet::comp
