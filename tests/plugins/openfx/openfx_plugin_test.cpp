// The OpenFX plug-in through the project's test host (ofx_test_host.h), against `rivulet comp`
// as the independent reference: the same plate, AOVs and parameters give the same pixels in the
// filter and general contexts, a proxy render equals the comp of the half-size plate, a render
// window equals the same region of the full frame, two threads equal one, a missing AOV frame
// fails with a message that the next good render clears, and a host without suites is refused.
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <future>
#include <string>

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfInputFile.h>
#include <OpenEXR/ImfOutputFile.h>
#include <gtest/gtest.h>

#include "cli/shell_run.h"
#include "ofx_test_host.h"
#include "rivulet/field/aov_frame.h"
#include "rivulet/field/height_field.h"
#include "rivulet/io/aov_writer.h"
#include "rivulet/io/vdb_writer.h"

namespace rivulet::ofx::testing {
namespace {

namespace fs = std::filesystem;

constexpr double kPaneW = 0.2, kPaneH = 0.1;
constexpr int kW = 240, kH = 120;  // plate (and AOV) size

std::string expand(const std::string& pattern, int f) {
  const std::size_t at = pattern.find("####");
  char digits[16];
  std::snprintf(digits, sizeof digits, "%04d", f);
  return pattern.substr(0, at) + digits + pattern.substr(at + 4);
}

// AOVs (and VDBs) of frames first..last: a drop sliding down 4 mm a frame beside a still one
// (none when `dry`).
void write_aovs(const std::string& pattern, int first, int last, bool dry = false,
                const std::string& vdb_pattern = "") {
  for (int f = first; f <= last; ++f) {
    std::vector<sim::Droplet> drops;
    if (!dry) {
      sim::Droplet d;
      d.id = 1;
      d.x_m = 0.12;
      d.y_m = 0.075 - 0.004 * f;
      d.volume_m3 = 20e-9;
      d.contact_angle_rad = 80.0 * M_PI / 180.0;
      drops.push_back(d);
      sim::Droplet e = d;
      e.id = 2;
      e.x_m = 0.05;
      e.y_m = 0.04;
      e.volume_m3 = 8e-9;
      drops.push_back(e);
    }
    const field::HeightField hf(drops, nullptr);
    field::AovFrame frame = field::rasterise_aovs(hf, nullptr, {kW, kH, kPaneW, kPaneH}, {});
    if (!dry) {  // a patch of wet film low on the pane, for the film's blur and ripple
      std::vector<float>& wet = frame.plane(field::AovChannel::Wetness);
      for (int j = kH * 2 / 3; j < kH - 5; ++j) {
        for (int i = kW / 4; i < kW * 3 / 4; ++i) {
          wet[static_cast<std::size_t>(j) * kW + i] =
              0.8f * std::sin(M_PI * (i - kW / 4) / (kW / 2));
        }
      }
    }
    io::AovHeader header;
    header.frame = f;
    header.pane_width_m = kPaneW;
    header.pane_height_m = kPaneH;
    header.glass_thickness_m = 0.005;
    io::write_aov_exr(expand(pattern, f), frame, header);
    if (!vdb_pattern.empty()) io::write_vdb(expand(vdb_pattern, f), hf, header);
  }
}

// A plate of `w` x `h` with structure at every scale: a gradient, stripes and alpha 1.
TopDownImage make_plate(int w, int h) {
  TopDownImage img;
  img.width = w;
  img.height = h;
  img.rgba.resize(static_cast<std::size_t>(w) * h * 4);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const float u = (x + 0.5f) / w, v = (y + 0.5f) / h;
      float* p = img.px(x, y);
      p[0] = 0.05f + 0.8f * u;
      p[1] = 0.1f + 0.6f * v;
      p[2] = 0.3f + 0.25f * std::sin(40.0f * u) * std::cos(23.0f * v);
      p[3] = 1.0f;
    }
  }
  return img;
}

// Averages 2x2 blocks: the plate a host hands a proxy render at scale 1/2.
TopDownImage half_size(const TopDownImage& full) {
  TopDownImage half;
  half.width = full.width / 2;
  half.height = full.height / 2;
  half.rgba.assign(static_cast<std::size_t>(half.width) * half.height * 4, 0.0f);
  for (int y = 0; y < half.height; ++y) {
    for (int x = 0; x < half.width; ++x) {
      for (int k = 0; k < 4; ++k) {
        half.px(x, y)[k] =
            0.25f * (full.px(2 * x, 2 * y)[k] + full.px(2 * x + 1, 2 * y)[k] +
                     full.px(2 * x, 2 * y + 1)[k] + full.px(2 * x + 1, 2 * y + 1)[k]);
      }
    }
  }
  return half;
}

void write_exr(const std::string& path, const TopDownImage& img) {
  Imf::Header header(img.width, img.height);
  const char* names[4] = {"R", "G", "B", "A"};
  Imf::FrameBuffer fb;
  for (int c = 0; c < 4; ++c) {
    header.channels().insert(names[c], Imf::Channel(Imf::FLOAT));
    fb.insert(names[c], Imf::Slice(Imf::FLOAT, (char*)(img.rgba.data() + c), sizeof(float) * 4,
                                   sizeof(float) * 4 * img.width));
  }
  Imf::OutputFile out(path.c_str(), header);
  out.setFrameBuffer(fb);
  out.writePixels(img.height);
}

// An EXR's RGBA over its display window (0 outside the data window); `prefix` for a layer.
TopDownImage read_exr(const std::string& path, const std::string& prefix = "",
                      const std::vector<std::string>& channels = {"R", "G", "B", "A"}) {
  Imf::InputFile in(path.c_str());
  const Imath::Box2i disp = in.header().displayWindow();
  TopDownImage img;
  img.width = disp.max.x - disp.min.x + 1;
  img.height = disp.max.y - disp.min.y + 1;
  img.rgba.assign(static_cast<std::size_t>(img.width) * img.height * 4, 0.0f);
  Imf::FrameBuffer fb;
  char* base = (char*)(img.rgba.data()) -
               (static_cast<std::ptrdiff_t>(disp.min.y) * img.width + disp.min.x) * 16;
  for (std::size_t c = 0; c < channels.size(); ++c) {
    fb.insert(prefix + channels[c], Imf::Slice(Imf::FLOAT, base + c * 4, sizeof(float) * 4,
                                               sizeof(float) * 4 * img.width));
  }
  in.setFrameBuffer(fb);
  const Imath::Box2i dw = in.header().dataWindow();
  in.readPixels(dw.min.y, dw.max.y);
  return img;
}

struct Difference {
  float max_abs = 0;
  long differing = 0;
};

// Compares `a` with the region of `b` starting at (x0, y0) (top-down coordinates).
Difference compare(const TopDownImage& a, const TopDownImage& b, int x0 = 0, int y0 = 0) {
  Difference d;
  for (int y = 0; y < a.height; ++y) {
    for (int x = 0; x < a.width; ++x) {
      for (int k = 0; k < 4; ++k) {
        const float e = std::abs(a.px(x, y)[k] - b.px(x + x0, y + y0)[k]);
        if (!(e <= d.max_abs)) d.max_abs = std::isnan(e) ? INFINITY : e;
        if (e != 0) ++d.differing;
      }
    }
  }
  return d;
}

class OpenFxPluginTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("rivulet-ofx-" + std::to_string(::getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    plate_ = make_plate(kW, kH);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string path(const std::string& name) const { return (dir_ / name).string(); }

  // The plate as a sequence frames first..last (the same pixels every frame).
  void write_plates(const TopDownImage& img, const std::string& pattern, int first, int last) {
    for (int f = first; f <= last; ++f) write_exr(expand(pattern, f), img);
  }

  // `rivulet comp` of one frame into out.####.exr (float); fails the test when it fails.
  TopDownImage cli_comp(const std::string& plate, const std::string& options, int frame,
                        const std::string& out = "out.####.exr") {
    const auto r = rivulet::test::run_shell(
        "rivulet comp -q --plate '" + plate + "' --aov '" + path("aov.####.exr") + "' --out '" +
            path(out) + "' --frames " + std::to_string(frame) + " --float " + options,
        dir_);
    EXPECT_EQ(r.status, 0) << r.output;
    return read_exr(expand(path(out), frame));
  }

  std::unique_ptr<Instance> instance(Host& host, const std::string& context) {
    auto inst = host.create(context);
    inst->set("aovFiles", path("aov.####.exr"));
    inst->set_source(to_host(plate_));
    return inst;
  }

  fs::path dir_;
  TopDownImage plate_;
};

TEST(OpenFxBundle, DescribesAnImageEffect) {
  Host host(RIVULET_OFX_BUNDLE);
  EXPECT_STREQ(host.plugin().pluginApi, "OfxImageEffectPluginAPI");
  EXPECT_EQ(host.plugin().apiVersion, 1);
  EXPECT_STREQ(host.plugin().pluginIdentifier, "org.rivulet.WaterOnGlass");
  PropertySet& d = host.descriptor_props();
  EXPECT_EQ(d.get_string(kOfxImageEffectPluginPropGrouping), "rivulet");
  EXPECT_EQ(d.get_string(kOfxPropLabel), "rivulet");
  EXPECT_EQ(d.get_string(kOfxImageEffectPropSupportedContexts, 0), kOfxImageEffectContextFilter);
  EXPECT_EQ(d.get_string(kOfxImageEffectPropSupportedContexts, 1), kOfxImageEffectContextGeneral);
  EXPECT_EQ(d.get_string(kOfxImageEffectPluginRenderThreadSafety), kOfxImageEffectRenderFullySafe);
  EXPECT_EQ(d.get_int(kOfxImageEffectPluginPropHostFrameThreading), 0);
  EXPECT_EQ(d.dimension(kOfxImageEffectPropSupportedPixelDepths), 3);
}

TEST(OpenFxBundle, RefusesAHostWithoutSuites) {
  EXPECT_EQ(load_without_suites(RIVULET_OFX_BUNDLE), kOfxStatErrMissingHostFeature);
}

// Default parameters (the CLI's defaults, trails over frames 1-4) in the filter context.
TEST_F(OpenFxPluginTest, FilterFrameEqualsTheCli) {
  write_aovs(path("aov.####.exr"), 1, 4);
  write_plates(plate_, path("plate.####.exr"), 1, 4);
  const TopDownImage ref =
      cli_comp(path("plate.####.exr"), "--plate-colorspace ACEScg --out-colorspace ACEScg", 4);
  Host host(RIVULET_OFX_BUNDLE);
  auto inst = instance(host, kOfxImageEffectContextFilter);
  inst->set("plateColorspace", std::string("ACEScg"));
  // The Source clip holds the plate as the host read it from the EXR file.
  inst->set_source(to_host(read_exr(expand(path("plate.####.exr"), 4))));
  const auto r = inst->render(4);
  ASSERT_EQ(r.status, kOfxStatOK) << r.persistent_message;
  EXPECT_EQ(r.persistent_message, "");
  EXPECT_EQ(inst->live_images(), 0);
  const TopDownImage got = to_top_down(r.output);
  const Difference d = compare(got, ref);
  EXPECT_EQ(d.max_abs, 0.0f) << d.differing << " samples differ";
  // The drops changed the frame: it is not the plate.
  EXPECT_GT(compare(got, plate_).differing, 100);
}

// Every look parameter away from its default, an environment map, a non-linear plate space,
// the general context (no Holdout connected).
TEST_F(OpenFxPluginTest, GeneralFrameWithLookParametersEqualsTheCli) {
  write_aovs(path("aov.####.exr"), 1, 4);
  write_plates(plate_, path("plate.####.exr"), 1, 4);
  write_exr(path("env.exr"), make_plate(64, 32));  // a lat-long sky the water reflects
  const TopDownImage ref = cli_comp(
      path("plate.####.exr"),
      "--plate-colorspace 'sRGB - Texture' --out-colorspace 'sRGB - Texture' --mode distort "
      "--fog 0.2 --tint 0.9,0.6,0.5 --highlight 2 --trails 3 --trail-alpha 0.2 --fstop 2.8 "
      "--focus-m 0.4 --film-blur-px 4 --film-distort-px 1 --plate-distance-m 6 --focal-mm 40 "
      "--env '" +
          path("env.exr") + "' --env-colorspace 'Linear Rec.709 (sRGB)'",
      4);
  Host host(RIVULET_OFX_BUNDLE);
  auto inst = instance(host, kOfxImageEffectContextGeneral);
  inst->set("plateColorspace", std::string("sRGB - Texture"));
  inst->set("mode", 0);
  inst->set("fog", 0.2);
  inst->set_rgb("tint", 0.9, 0.6, 0.5);
  inst->set("highlight", 2.0);
  inst->set("trails", 3);
  inst->set("trailAlpha", 0.2);
  inst->set("fstop", 2.8);
  inst->set("focusM", 0.4);
  inst->set("filmBlurPx", 4.0);
  inst->set("filmDistortPx", 1.0);
  inst->set("plateDistanceM", 6.0);
  inst->set("focalMm", 40.0);
  inst->set("environment", path("env.exr"));
  inst->set("environmentColorspace", std::string("Linear Rec.709 (sRGB)"));
  const auto r = inst->render(4);
  ASSERT_EQ(r.status, kOfxStatOK) << r.persistent_message;
  const Difference d = compare(to_top_down(r.output), ref);
  EXPECT_EQ(d.max_abs, 0.0f) << d.differing << " samples differ";
}

// The Holdout's alpha 1 keeps the drops out: the left half is the plate, the right half the
// comp.
TEST_F(OpenFxPluginTest, HoldoutKeepsTheDropsOut) {
  write_aovs(path("aov.####.exr"), 1, 2);
  write_plates(plate_, path("plate.####.exr"), 1, 2);
  const TopDownImage ref =
      cli_comp(path("plate.####.exr"), "--plate-colorspace ACEScg --out-colorspace ACEScg", 2);
  TopDownImage matte = plate_;
  for (int y = 0; y < kH; ++y) {
    for (int x = 0; x < kW; ++x) matte.px(x, y)[3] = x < kW / 2 ? 1.0f : 0.0f;
  }
  Host host(RIVULET_OFX_BUNDLE);
  auto inst = instance(host, kOfxImageEffectContextGeneral);
  inst->set("plateColorspace", std::string("ACEScg"));
  inst->set_holdout(to_host(matte));
  const auto r = inst->render(2);
  ASSERT_EQ(r.status, kOfxStatOK) << r.persistent_message;
  const TopDownImage got = to_top_down(r.output);
  TopDownImage left, right;
  left.width = right.width = kW / 2;
  left.height = right.height = kH;
  for (TopDownImage* half : {&left, &right}) {
    half->rgba.resize(static_cast<std::size_t>(kW / 2) * kH * 4);
    for (int y = 0; y < kH; ++y) {
      for (int x = 0; x < kW / 2; ++x) {
        std::copy_n(got.px(x + (half == &right ? kW / 2 : 0), y), 4, half->px(x, y));
      }
    }
  }
  EXPECT_EQ(compare(left, plate_).max_abs, 0.0f);
  EXPECT_GT(compare(left, ref).differing, 10);  // the still drop sits on the left
  EXPECT_EQ(compare(right, ref, kW / 2, 0).max_abs, 0.0f);
}

// A proxy render at scale 1/2 is the comp of the half-size plate with the pixel sizes halved.
TEST_F(OpenFxPluginTest, HalfScaleEqualsTheCompOfTheHalfPlate) {
  write_aovs(path("aov.####.exr"), 1, 3);
  const TopDownImage half = half_size(plate_);
  write_plates(half, path("half.####.exr"), 1, 3);
  const TopDownImage ref =
      cli_comp(path("half.####.exr"),
               "--plate-colorspace ACEScg --out-colorspace ACEScg --film-blur-px 3 "
               "--film-distort-px 1",
               3);
  Host host(RIVULET_OFX_BUNDLE);
  auto inst = instance(host, kOfxImageEffectContextFilter);
  inst->set("plateColorspace", std::string("ACEScg"));
  inst->set_source(to_host(half), OfxRectD{0, 0, double(kW), double(kH)});
  const auto r = inst->render(3, 0.5);
  ASSERT_EQ(r.status, kOfxStatOK) << r.persistent_message;
  ASSERT_EQ(r.output.bounds.x2, kW / 2);
  ASSERT_EQ(r.output.bounds.y2, kH / 2);
  const Difference d = compare(to_top_down(r.output), ref);
  EXPECT_EQ(d.max_abs, 0.0f) << d.differing << " samples differ";
}

// A render window is the same region of the full render; the effect asks for all the Source.
TEST_F(OpenFxPluginTest, RenderWindowIsARegionOfTheFullFrame) {
  write_aovs(path("aov.####.exr"), 1, 2);
  Host host(RIVULET_OFX_BUNDLE);
  auto inst = instance(host, kOfxImageEffectContextFilter);
  const auto full = inst->render(2);
  ASSERT_EQ(full.status, kOfxStatOK) << full.persistent_message;
  const OfxRectI window{130, 20, 200, 75};  // host coordinates, y up: over the sliding drop
  const auto part = inst->render(2, 1.0, window);
  ASSERT_EQ(part.status, kOfxStatOK) << part.persistent_message;
  const TopDownImage whole = to_top_down(full.output);
  const Difference d = compare(to_top_down(part.output), whole, window.x1, kH - window.y2);
  EXPECT_EQ(d.max_abs, 0.0f) << d.differing << " samples differ";
  const OfxRectD roi = inst->source_roi(2, {130, 20, 200, 75});
  EXPECT_EQ(roi.x1, 0);
  EXPECT_EQ(roi.y1, 0);
  EXPECT_EQ(roi.x2, kW);
  EXPECT_EQ(roi.y2, kH);
}

// Frames 2 and 3 from two host threads at once (one instance, one cache) equal the same frames
// one after the other.
TEST_F(OpenFxPluginTest, TwoThreadsEqualOneAfterTheOther) {
  write_aovs(path("aov.####.exr"), 1, 3);
  Host host(RIVULET_OFX_BUNDLE);
  auto inst = instance(host, kOfxImageEffectContextFilter);
  const auto two = inst->render(2);
  const auto three = inst->render(3);
  ASSERT_EQ(two.status, kOfxStatOK) << two.persistent_message;
  ASSERT_EQ(three.status, kOfxStatOK) << three.persistent_message;
  auto other = instance(host, kOfxImageEffectContextFilter);
  auto a = std::async(std::launch::async, [&] { return other->render(2); });
  auto b = std::async(std::launch::async, [&] { return other->render(3); });
  const auto ra = a.get(), rb = b.get();
  ASSERT_EQ(ra.status, kOfxStatOK) << ra.persistent_message;
  ASSERT_EQ(rb.status, kOfxStatOK) << rb.persistent_message;
  EXPECT_EQ(ra.output.bytes, two.output.bytes);
  EXPECT_EQ(rb.output.bytes, three.output.bytes);
  EXPECT_NE(two.output.bytes, three.output.bytes);
}

TEST_F(OpenFxPluginTest, MissingAovFrameFailsWithAMessageAndTheNextRenderWorks) {
  write_aovs(path("aov.####.exr"), 1, 3);
  fs::remove(path("aov.0002.exr"));
  Host host(RIVULET_OFX_BUNDLE);
  auto inst = instance(host, kOfxImageEffectContextFilter);
  inst->set("trails", 1);
  const auto bad = inst->render(2);
  EXPECT_EQ(bad.status, kOfxStatFailed);
  EXPECT_EQ(bad.persistent_message, "OfxMessageError: AOV frame 2 is missing: '" +
                                        path("aov.0002.exr") + "' does not exist (the AOVs '" +
                                        path("aov.####.exr") + "' have frames 1,3)");
  EXPECT_EQ(inst->live_images(), 0);
  const auto good = inst->render(3);
  EXPECT_EQ(good.status, kOfxStatOK);
  EXPECT_EQ(good.persistent_message, "");
  // With trails, frame 3 needs frame 2 too, and says so.
  inst->set("trails", 3);
  const auto trails = inst->render(3);
  EXPECT_EQ(trails.status, kOfxStatFailed);
  EXPECT_NE(trails.persistent_message.find("AOV frame 2 (for the trails of frame 3) is missing"),
            std::string::npos)
      << trails.persistent_message;
}

TEST_F(OpenFxPluginTest, BadColourSpaceFailsWithTheValidNames) {
  write_aovs(path("aov.####.exr"), 1, 1);
  Host host(RIVULET_OFX_BUNDLE);
  auto inst = instance(host, kOfxImageEffectContextFilter);
  inst->set("plateColorspace", std::string("ACEScgg"));
  const auto r = inst->render(1);
  EXPECT_EQ(r.status, kOfxStatFailed);
  EXPECT_NE(r.persistent_message.find("ACEScgg"), std::string::npos) << r.persistent_message;
  EXPECT_NE(r.persistent_message.find("ACEScg"), std::string::npos) << r.persistent_message;
}

TEST_F(OpenFxPluginTest, DryPaneIsAnIdentity) {
  write_aovs(path("aov.####.exr"), 1, 2, true);
  Host host(RIVULET_OFX_BUNDLE);
  auto inst = instance(host, kOfxImageEffectContextFilter);
  EXPECT_EQ(inst->is_identity(2), std::make_pair(kOfxStatOK, std::string("Source")));
  inst->set("fog", 0.3);  // fog covers dry glass too
  EXPECT_EQ(inst->is_identity(2).first, kOfxStatReplyDefault);
  // The sim run again, wet this time: the rewritten files are read again.
  inst->set("fog", 0.0);
  write_aovs(path("aov.####.exr"), 1, 2);
  EXPECT_EQ(inst->is_identity(2).first, kOfxStatReplyDefault);
}

// The Output choices equal the CLI's extra layers: drops only = `drops.*`, STMap = `stmap.R/G`.
TEST_F(OpenFxPluginTest, OutputChoicesEqualTheCliLayers) {
  write_aovs(path("aov.####.exr"), 1, 2);
  write_plates(plate_, path("plate.####.exr"), 1, 2);
  cli_comp(path("plate.####.exr"),
           "--plate-colorspace ACEScg --out-colorspace ACEScg --layers drops,stmap", 2);
  const TopDownImage drops = read_exr(expand(path("out.####.exr"), 2), "drops.");
  TopDownImage stmap = read_exr(expand(path("out.####.exr"), 2), "stmap.", {"R", "G"});
  for (std::size_t i = 3; i < stmap.rgba.size(); i += 4) stmap.rgba[i] = 1.0f;
  Host host(RIVULET_OFX_BUNDLE);
  auto inst = instance(host, kOfxImageEffectContextFilter);
  inst->set("plateColorspace", std::string("ACEScg"));
  inst->set("output", 1);
  const auto r_drops = inst->render(2);
  ASSERT_EQ(r_drops.status, kOfxStatOK) << r_drops.persistent_message;
  EXPECT_EQ(compare(to_top_down(r_drops.output), drops).max_abs, 0.0f);
  EXPECT_GT(compare(to_top_down(r_drops.output),
                    TopDownImage{kW, kH, std::vector<float>(kW * kH * 4, 0.0f)})
                .differing,
            100);  // there are drops in the layer
  inst->set("output", 2);
  const auto r_stmap = inst->render(2);
  ASSERT_EQ(r_stmap.status, kOfxStatOK) << r_stmap.persistent_message;
  EXPECT_EQ(compare(to_top_down(r_stmap.output), stmap).max_abs, 0.0f);
}

// 8-bit and 16-bit clips: the output is the CLI's float frame of the same (quantised) plate,
// clamped and rounded to the depth.
TEST_F(OpenFxPluginTest, IntegerDepthsAreTheFloatFrameRounded) {
  write_aovs(path("aov.####.exr"), 1, 2);
  Host host(RIVULET_OFX_BUNDLE);
  for (const auto& [depth, levels] : {std::pair<std::string, float>{kOfxBitDepthByte, 255.0f},
                                      std::pair<std::string, float>{kOfxBitDepthShort, 65535.0f}}) {
    TopDownImage quantised = plate_;
    for (float& v : quantised.rgba) v = std::lround(v * levels) / levels;
    write_plates(quantised, path("q.####.exr"), 2, 2);
    const TopDownImage ref =
        cli_comp(path("q.####.exr"), "--plate-colorspace ACEScg --out-colorspace ACEScg", 2);
    auto inst = host.create(kOfxImageEffectContextFilter);
    inst->set("aovFiles", path("aov.####.exr"));
    inst->set("plateColorspace", std::string("ACEScg"));
    inst->set_source(to_host(plate_, depth));
    const auto r = inst->render(2);
    ASSERT_EQ(r.status, kOfxStatOK) << r.persistent_message;
    ASSERT_EQ(r.output.depth, depth);
    TopDownImage expected = ref;
    for (float& v : expected.rgba) v = std::lround(std::clamp(v, 0.0f, 1.0f) * levels) / levels;
    EXPECT_EQ(compare(to_top_down(r.output), expected).max_abs, 0.0f) << depth;
  }
}

// Raytrace through the VDB level sets equals the CLI's; a missing and a damaged VDB fail the
// render with the file named.
TEST_F(OpenFxPluginTest, RaytraceEqualsTheCliAndNamesABadVdb) {
  write_aovs(path("aov.####.exr"), 1, 3, false, path("drops.####.vdb"));
  write_plates(plate_, path("plate.####.exr"), 1, 3);
  const TopDownImage ref = cli_comp(path("plate.####.exr"),
                                    "--plate-colorspace ACEScg --out-colorspace ACEScg --mode "
                                    "raytrace --trails 1 --vdb '" +
                                        path("drops.####.vdb") + "'",
                                    3);
  Host host(RIVULET_OFX_BUNDLE);
  auto inst = instance(host, kOfxImageEffectContextFilter);
  inst->set("plateColorspace", std::string("ACEScg"));
  inst->set("mode", 2);
  inst->set("trails", 1);
  inst->set("vdbFiles", path("drops.####.vdb"));
  const auto r = inst->render(3);
  ASSERT_EQ(r.status, kOfxStatOK) << r.persistent_message;
  EXPECT_EQ(compare(to_top_down(r.output), ref).max_abs, 0.0f);
  fs::remove(path("drops.0002.vdb"));
  const auto missing = inst->render(2);
  EXPECT_EQ(missing.status, kOfxStatFailed);
  EXPECT_EQ(missing.persistent_message, "OfxMessageError: VDB frame 2 is missing: '" +
                                            path("drops.0002.vdb") + "' does not exist");
  { std::ofstream(path("drops.0001.vdb"), std::ios::trunc) << "not a VDB"; }
  const auto damaged = inst->render(1);
  EXPECT_EQ(damaged.status, kOfxStatFailed);
  EXPECT_NE(damaged.persistent_message.find(path("drops.0001.vdb")), std::string::npos)
      << damaged.persistent_message;
}

// The frame docs/plugins.md shows: 40 drops of 5-120 uL over the test plate at 480 x 240,
// rendered through the test host. Run on purpose with RIVULET_OFX_DOC_FRAME=out.exr and
// --gtest_also_run_disabled_tests.
TEST_F(OpenFxPluginTest, DISABLED_DocumentationFrame) {
  const char* out = std::getenv("RIVULET_OFX_DOC_FRAME");
  ASSERT_NE(out, nullptr);
  constexpr int w = 480, h = 240;
  std::vector<sim::Droplet> drops;
  for (int k = 0; k < 40; ++k) {
    sim::Droplet d;
    d.id = static_cast<std::uint64_t>(k + 1);
    d.x_m = 0.01 + 0.18 * std::fmod(k * 0.618034, 1.0);
    d.y_m = 0.01 + 0.08 * std::fmod(k * 0.4142136 + 0.1, 1.0);
    d.volume_m3 = (5 + 115 * std::fmod(k * 0.3027756, 1.0)) * 1e-9;
    d.contact_angle_rad = 75.0 * M_PI / 180.0;
    drops.push_back(d);
  }
  const field::HeightField hf(drops, nullptr);
  const field::AovFrame frame = field::rasterise_aovs(hf, nullptr, {w, h, kPaneW, kPaneH}, {});
  io::AovHeader header;
  header.frame = 1;
  header.pane_width_m = kPaneW;
  header.pane_height_m = kPaneH;
  header.glass_thickness_m = 0.005;
  io::write_aov_exr(path("aov.0001.exr"), frame, header);
  Host host(RIVULET_OFX_BUNDLE);
  auto inst = instance(host, kOfxImageEffectContextFilter);
  inst->set_source(to_host(make_plate(w, h)));
  const auto r = inst->render(1);
  ASSERT_EQ(r.status, kOfxStatOK) << r.persistent_message;
  write_exr(out, to_top_down(r.output));
}

// Scrubbing back to a frame uses the AOVs the instance read (a file damaged behind its back with
// its time kept is not read again); a file written again is read again, and a damaged one
// fails the render naming it.
TEST_F(OpenFxPluginTest, CachedAovsAreNotReadAgainUntilRewritten) {
  write_aovs(path("aov.####.exr"), 1, 2);
  Host host(RIVULET_OFX_BUNDLE);
  auto inst = instance(host, kOfxImageEffectContextFilter);
  const auto first = inst->render(2);
  ASSERT_EQ(first.status, kOfxStatOK) << first.persistent_message;
  const std::string aov = path("aov.0002.exr");
  const auto written = fs::last_write_time(aov);
  { std::ofstream(aov, std::ios::trunc) << "not an EXR"; }
  fs::last_write_time(aov, written);
  const auto again = inst->render(2);
  ASSERT_EQ(again.status, kOfxStatOK) << again.persistent_message;
  EXPECT_EQ(again.output.bytes, first.output.bytes);
  fs::last_write_time(aov, written + std::chrono::seconds(5));
  const auto damaged = inst->render(2);
  EXPECT_EQ(damaged.status, kOfxStatFailed);
  EXPECT_NE(damaged.persistent_message.find(aov), std::string::npos) << damaged.persistent_message;
}

}  // namespace
}  // namespace rivulet::ofx::testing
