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

#include "comp/comp_job_fixture.h"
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
using namespace testing;  // the fixture (comp/comp_job_fixture.h)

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

TEST_F(CompJobTest, CompressionIsThePlatesUnlessGiven) {
  write_plates(path("plate.####.exr"), 1, 1, Imf::PIZ_COMPRESSION);
  write_aovs(path("a.####.exr"), 1, 1);
  CompJob j = job(path("a.####.exr"), path("o.####.exr"), "1");
  run_comp_job(j);
  EXPECT_EQ(Imf::InputFile(path("o.0001.exr").c_str()).header().compression(),
            Imf::PIZ_COMPRESSION);
  j.compression = "rle";
  run_comp_job(j);
  EXPECT_EQ(Imf::InputFile(path("o.0001.exr").c_str()).header().compression(),
            Imf::RLE_COMPRESSION);
  j.compression = "dwaa";  // lossy, with the stmap layer (data) in the job
  EXPECT_THAT(test::error_text<UsageError>([&] { run_comp_job(j); }),
              ::testing::HasSubstr("--compression dwaa is lossy and would change the data layers"));
  j.compression = "zip9";
  EXPECT_THAT(test::error_text<UsageError>([&] { run_comp_job(j); }),
              ::testing::HasSubstr("--compression 'zip9' is unknown; expected one of none, rle"));
  // A DWAA plate: the beauty alone keeps it, with data layers the comp falls back to ZIP.
  write_plates(path("plate.####.exr"), 1, 1, Imf::DWAA_COMPRESSION);
  j.compression.clear();
  run_comp_job(j);
  EXPECT_EQ(Imf::InputFile(path("o.0001.exr").c_str()).header().compression(),
            Imf::ZIP_COMPRESSION);
  j.layers = {};
  run_comp_job(j);
  EXPECT_EQ(Imf::InputFile(path("o.0001.exr").c_str()).header().compression(),
            Imf::DWAA_COMPRESSION);
}

TEST_F(CompJobTest, OutputCarriesTheChromaticitiesOfItsSpace) {
  // The plate has none; ACEScg is AP1 with the ACES white, linear Rec.709 is BT.709's D65.
  write_plates(path("plate.####.exr"), 1, 1);
  write_aovs(path("a.####.exr"), 1, 1);
  CompJob j = job(path("a.####.exr"), path("o.####.exr"), "1");
  const auto chromaticities = [&](const std::string& space) {
    j.out_color.colorspace = space;
    run_comp_job(j);
    Imf::InputFile in(path("o.0001.exr").c_str());
    EXPECT_TRUE(Imf::hasChromaticities(in.header())) << space;
    return Imf::chromaticities(in.header());
  };
  const Imf::Chromaticities ap1 = chromaticities("ACEScg");
  EXPECT_NEAR(ap1.red.x, 0.713, 1e-4);
  EXPECT_NEAR(ap1.green.y, 0.830, 1e-4);
  EXPECT_NEAR(ap1.white.x, 0.32168, 1e-5);
  const Imf::Chromaticities rec709 = chromaticities("Linear Rec.709 (sRGB)");
  EXPECT_NEAR(rec709.red.x, 0.64, 2e-3);
  EXPECT_NEAR(rec709.green.y, 0.60, 2e-3);
  EXPECT_NEAR(rec709.blue.x, 0.15, 2e-3);
  EXPECT_NEAR(rec709.white.x, 0.3127, 1e-5);
  EXPECT_NEAR(rec709.white.y, 0.3290, 1e-5);
}

// A matte over the plate's format: alpha 1 left of column `edge`, 0 right of it.
void write_matte(const std::string& file, int edge) {
  Imf::Header header(kW, kH);
  std::vector<float> a(static_cast<std::size_t>(kW) * kH);
  for (int y = 0; y < kH; ++y) {
    for (int x = 0; x < kW; ++x) a[static_cast<std::size_t>(y) * kW + x] = x < edge ? 1.0f : 0.0f;
  }
  Imf::FrameBuffer fb;
  for (const char* c : {"R", "G", "B", "A"}) {
    header.channels().insert(c, Imf::Channel(Imf::FLOAT));
    fb.insert(c, Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(a.data()), sizeof(float),
                            sizeof(float) * kW));
  }
  Imf::OutputFile out(file.c_str(), header);
  out.setFrameBuffer(fb);
  out.writePixels(kH);
}

TEST_F(CompJobTest, HoldoutGivesThePlateExactlyInsideTheMatte) {
  // Drop e sits at pixel (80, 80), left of the matte's edge at column 160; drop 1 right of it.
  write_plates(path("plate.####.exr"), 1, 1);
  write_aovs(path("a.####.exr"), 1, 1);
  write_matte(path("matte.0001.exr"), 160);
  for (const char* space : {"ACEScg", "ARRI LogC3 (EI800)"}) {
    CompJob j = job(path("a.####.exr"), path("o.####.exr"), "1");
    j.trails = {1, 0.07};
    j.plate_colorspace = space;
    j.out_color.colorspace = space;
    j.out_half = false;
    run_comp_job(j);
    const Channels free = read_all(path("o.0001.exr"));
    j.holdout = path("matte.####.exr");
    run_comp_job(j);
    const Channels held = read_all(path("o.0001.exr")), p = read_all(path("plate.0001.exr"));
    ASSERT_EQ(held.data, p.data);  // no drop outside the plate's window is left to grow it
    long differs_free = 0, differs_right = 0;
    for (const char* c : {"R", "G", "B", "A"}) {
      for (int y = p.data.min.y; y <= p.data.max.y; ++y) {
        for (int x = p.data.min.x; x <= p.data.max.x; ++x) {
          const float plate = value_at(p, c, x, y);
          if (x < 160) {
            ASSERT_EQ(value_at(held, c, x, y), plate) << space << " " << c << " " << x << "," << y;
            ASSERT_EQ(value_at(held, "drops.A", x, y), 0.0f);
            differs_free += value_at(free, c, x, y) != plate;
          } else {
            differs_right += value_at(held, c, x, y) != value_at(free, c, x, y);
          }
        }
      }
    }
    EXPECT_GT(differs_free, 100) << space;  // there was a drop to hold out
    EXPECT_EQ(differs_right, 0) << space;   // and the rest is the comp as it was
  }
}

TEST_F(CompJobTest, HoldoutOfAnotherFormatIsRefusedByName) {
  write_plates(path("plate.####.exr"), 1, 1);
  write_aovs(path("a.####.exr"), 1, 1);
  Imf::Header header(kW / 2, kH);
  header.channels().insert("Y", Imf::Channel(Imf::FLOAT));
  std::vector<float> a(static_cast<std::size_t>(kW / 2) * kH, 1.0f);
  Imf::FrameBuffer fb;
  fb.insert("Y", Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(a.data()), sizeof(float),
                            sizeof(float) * (kW / 2)));
  {
    Imf::OutputFile out(path("small.exr").c_str(), header);
    out.setFrameBuffer(fb);
    out.writePixels(kH);
  }
  CompJob j = job(path("a.####.exr"), path("o.####.exr"), "1");
  j.holdout = path("small.exr");
  EXPECT_THAT(test::error_text<ValueError>([&] { run_comp_job(j); }),
              ::testing::HasSubstr("small.exr': its display window (0 0) - (159 159) differs "
                                   "from the plate's (0 0) - (319 159)"));
}

// Sum and row-weighted sum of channel `name` over columns x0..x1 of the data window.
std::pair<double, double> column_moments(const Channels& c, const std::string& name, int x0,
                                         int x1) {
  double sum = 0, sum_y = 0;
  for (int y = c.data.min.y; y <= c.data.max.y; ++y) {
    for (int x = x0; x <= x1; ++x) {
      const float v = value_at(c, name, x, y);
      if (std::isfinite(v)) {
        sum += v;
        sum_y += v * (y + 0.5);
      }
    }
  }
  return {sum, sum_y};
}

// Rows of column x where channel `name` exceeds `threshold`.
int rows_above(const Channels& c, const std::string& name, int x, float threshold) {
  int n = 0;
  for (int y = c.data.min.y; y <= c.data.max.y; ++y) n += value_at(c, name, x, y) > threshold;
  return n;
}

TEST_F(CompJobTest, MotionLayersAgreeWithTheDropsDisplacementInPlatePixels) {
  // Drop 1 slides 4 mm a frame down a pane 1600 plate pixels a metre wide: 6.4 px a frame.
  write_plates(path("plate.####.exr"), 1, 2);
  write_aovs(path("a.####.exr"), 1, 2);
  CompJob j = job(path("a.####.exr"), path("o.####.exr"), "1-2");
  j.trails = {1, 0.07};
  j.layers = {true, false, false, true};
  run_comp_job(j);
  const Channels f1 = read_all(path("o.0001.exr")), f2 = read_all(path("o.0002.exr"));
  const auto [a1, ay1] = column_moments(f1, "drops.A", 140, 180);
  const auto [a2, ay2] = column_moments(f2, "drops.A", 140, 180);
  const double moved_down_px = ay2 / a2 - ay1 / a1;
  EXPECT_NEAR(moved_down_px, 6.4, 0.2);
  const int cy = static_cast<int>(ay1 / a1);
  EXPECT_NEAR(value_at(f1, "forward.v", 160, cy), -moved_down_px, 0.2);  // v up
  EXPECT_NEAR(value_at(f1, "backward.v", 160, cy), moved_down_px, 0.2);
  EXPECT_NEAR(value_at(f1, "forward.u", 160, cy), 0.0, 1e-3);
  EXPECT_FLOAT_EQ(value_at(f1, "forward.A", 160, cy), 1.0f);
  // The resting drop (80, 80) and dry glass have none.
  EXPECT_EQ(value_at(f1, "forward.v", 80, 80), 0.0f);
  EXPECT_EQ(value_at(f1, "backward.u", 250, 120), 0.0f);
}

TEST_F(CompJobTest, ShutterStreaksAMovingDropByItsTravelAndKeepsARestingOne) {
  write_plates(path("plate.####.exr"), 1, 1);
  write_aovs(path("a.####.exr"), 1, 1);
  CompJob j = job(path("a.####.exr"), path("sharp.####.exr"), "1");
  j.trails = {1, 0.07};
  j.layers = {true, false, false};
  run_comp_job(j);
  j.out = path("blur.####.exr");
  j.shutter = 1.0;  // the drop travels 6.4 px while the shutter is open
  run_comp_job(j);
  const Channels sharp = read_all(path("sharp.0001.exr")), blur = read_all(path("blur.0001.exr"));
  const int grown =
      rows_above(blur, "drops.A", 160, 0.02f) - rows_above(sharp, "drops.A", 160, 0.02f);
  EXPECT_NEAR(grown, 6.4, 1.5);
  const auto [a_sharp, unused1] = column_moments(sharp, "drops.A", 140, 180);
  const auto [a_blur, unused2] = column_moments(blur, "drops.A", 140, 180);
  EXPECT_NEAR(a_blur, a_sharp, 0.02 * a_sharp);  // the water is spread, not lost
  for (int y = 60; y <= 100; ++y) {
    for (int x = 60; x <= 100; ++x) {
      for (const char* c : {"drops.R", "drops.A"}) {
        ASSERT_EQ(value_at(blur, c, x, y), value_at(sharp, c, x, y)) << c << " " << x << "," << y;
      }
    }
  }
}

}  // namespace
}  // namespace rivulet::comp
