// The comp job's test fixture: a temporary folder, AOVs of one drop sliding down rasterised by
// the field module, plates written with OpenEXR, and a job over them.
#pragma once

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfOutputFile.h>
#include <OpenEXR/ImfStandardAttributes.h>
#include <gtest/gtest.h>

#include "rivulet/comp/comp_job.h"
#include "rivulet/field/aov_frame.h"
#include "rivulet/field/height_field.h"
#include "rivulet/io/aov_writer.h"
#include "rivulet/io/vdb_writer.h"

namespace rivulet::comp::testing {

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
        d.vy_m_s = -0.004 * 24;  // 4 mm a frame at the AOVs' 24 fps
        d.volume_m3 = 20e-9;
        d.contact_angle_rad = 80.0 * M_PI / 180.0;
        drops.push_back(d);
        sim::Droplet e = d;
        e.id = 2;
        e.x_m = 0.05;
        e.y_m = 0.05;
        e.vy_m_s = 0;  // at rest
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
  void write_plates(const std::string& pattern, int first, int last,
                    Imf::Compression compression = Imf::ZIP_COMPRESSION) {
    for (int f = first; f <= last; ++f) {
      Imf::Header header(kW, kH);
      header.compression() = compression;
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

}  // namespace rivulet::comp::testing
