// Multi-channel AOV EXR writer, OpenEXR scanline API (DESIGN.md "Per-frame outputs").
#include "rivulet/io/aov_writer.h"

#include <algorithm>
#include <vector>

#include <Imath/half.h>
#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFloatAttribute.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfFramesPerSecond.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfIntAttribute.h>
#include <OpenEXR/ImfOutputFile.h>
#include <OpenEXR/ImfStandardAttributes.h>
#include <OpenEXR/ImfStringAttribute.h>
#include <OpenEXR/ImfVecAttribute.h>
#include <fmt/format.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "rivulet/core/atomic_file.h"
#include "rivulet/core/error.h"
#include "rivulet/io/exr_threads.h"

namespace rivulet::io {

AovCompression parse_aov_compression(const std::string& name) {
  if (name == "zip") return AovCompression::Zip;
  if (name == "zips") return AovCompression::Zips;
  if (name == "piz") return AovCompression::Piz;
  if (name == "rle") return AovCompression::Rle;
  if (name == "none") return AovCompression::None;
  if (name == "dwaa" || name == "dwab" || name == "b44" || name == "b44a" || name == "pxr24") {
    throw UsageError(fmt::format(
        "--compression {}: lossy compression is refused for AOVs (they are data: {} changes "
        "values{}); use zip, zips, piz, rle or none",
        name, name,
        name.rfind("dwa", 0) == 0 ? ", and DWA treats every *.Y channel as luminance" : ""));
  }
  throw UsageError(
      fmt::format("--compression '{}' is unknown; expected zip, zips, piz, rle or none", name));
}

const char* aov_compression_name(AovCompression c) {
  switch (c) {
    case AovCompression::Zip:
      return "zip";
    case AovCompression::Zips:
      return "zips";
    case AovCompression::Piz:
      return "piz";
    case AovCompression::Rle:
      return "rle";
    case AovCompression::None:
      return "none";
  }
  return "zip";
}

bool aov_channel_is_float(field::AovChannel c) {
  return c == field::AovChannel::Thickness || c == field::AovChannel::Mass ||
         c == field::AovChannel::DropId;
}

namespace {

/// Rows converted to half per band: a multiple of every compression's block height (PIZ: 32).
constexpr int kBandRows = 128;

Imf::Compression to_imf(AovCompression c) {
  switch (c) {
    case AovCompression::Zip:
      return Imf::ZIP_COMPRESSION;
    case AovCompression::Zips:
      return Imf::ZIPS_COMPRESSION;
    case AovCompression::Piz:
      return Imf::PIZ_COMPRESSION;
    case AovCompression::Rle:
      return Imf::RLE_COMPRESSION;
    case AovCompression::None:
      return Imf::NO_COMPRESSION;
  }
  return Imf::ZIP_COMPRESSION;
}

}  // namespace

void write_aov_exr(const std::string& path, const field::AovFrame& frame, const AovHeader& header,
                   AovCompression compression) {
  const std::size_t n = static_cast<std::size_t>(frame.width) * frame.height;
  if (frame.width <= 0 || frame.height <= 0)
    throw IoError(
        fmt::format("cannot write '{}': empty AOV raster {}x{}", path, frame.width, frame.height));
  for (std::size_t c = 0; c < field::kAovChannelCount; ++c)
    if (frame.planes[c].size() != n)
      throw IoError(fmt::format("cannot write '{}': channel {} has {} values, expected {}", path,
                                field::kAovChannelNames[c], frame.planes[c].size(), n));

  core::AtomicFile file(path);
  try {
    Imf::Header h(frame.width, frame.height);
    h.compression() = to_imf(compression);
    h.lineOrder() = Imf::INCREASING_Y;
    if (header.pane_width_m > 0 && header.pane_height_m > 0)
      h.pixelAspectRatio() = static_cast<float>((header.pane_width_m / frame.width) /
                                                (header.pane_height_m / frame.height));
    Imf::addFramesPerSecond(h, Imf::guessExactFps(header.fps));
    h.insert(kAttrFrame, Imf::IntAttribute(header.frame));
    h.insert(kAttrPaneSize,
             Imf::V2fAttribute(Imath::V2f(static_cast<float>(header.pane_width_m),
                                          static_cast<float>(header.pane_height_m))));
    h.insert(kAttrDropsSide, Imf::StringAttribute(sim::drops_side_name(header.drops_side)));
    h.insert(kAttrGlassThickness,
             Imf::FloatAttribute(static_cast<float>(header.glass_thickness_m)));
    h.insert(kAttrVersion, Imf::StringAttribute(header.version));
    h.insert(kAttrConfigHash, Imf::StringAttribute(header.config_hash));
    h.insert(kAttrCommandLine, Imf::StringAttribute(header.command_line));

    for (std::size_t c = 0; c < field::kAovChannelCount; ++c)
      h.channels().insert(
          field::kAovChannelNames[c],
          Imf::Channel(aov_channel_is_float(static_cast<field::AovChannel>(c)) ? Imf::FLOAT
                                                                               : Imf::HALF));
    const int threads = exr_thread_count();
    Imf::OutputFile out(file.temp_path().c_str(), h, threads);
    // OpenEXR converts pixel types only when reading, so the half channels are converted here, a
    // band of rows at a time into one reused buffer, while OpenEXR compresses in its threads.
    const std::size_t w = static_cast<std::size_t>(frame.width);
    std::vector<half> band(field::kAovChannelCount * kBandRows * w);
    for (int y0 = 0; y0 < frame.height; y0 += kBandRows) {
      const int rows = std::min(kBandRows, frame.height - y0);
      tbb::parallel_for(tbb::blocked_range<int>(0, rows, 8), [&](const tbb::blocked_range<int>& r) {
        for (std::size_t c = 0; c < field::kAovChannelCount; ++c) {
          if (aov_channel_is_float(static_cast<field::AovChannel>(c))) continue;
          for (int y = r.begin(); y != r.end(); ++y) {
            const float* src = frame.planes[c].data() + (static_cast<std::size_t>(y0) + y) * w;
            half* dst = band.data() + (c * kBandRows + y) * w;
            for (std::size_t x = 0; x < w; ++x) dst[x] = half(src[x]);
          }
        }
      });
      Imf::FrameBuffer fb;
      for (std::size_t c = 0; c < field::kAovChannelCount; ++c) {
        if (aov_channel_is_float(static_cast<field::AovChannel>(c))) {
          fb.insert(field::kAovChannelNames[c],
                    Imf::Slice(Imf::FLOAT,
                               reinterpret_cast<char*>(const_cast<float*>(frame.planes[c].data())),
                               sizeof(float), sizeof(float) * w));
        } else {
          // Slice::Make offsets the base so that row y0 lands at the band's first row.
          fb.insert(field::kAovChannelNames[c],
                    Imf::Slice::Make(Imf::HALF, band.data() + c * kBandRows * w, Imath::V2i(0, y0),
                                     frame.width, rows, sizeof(half), sizeof(half) * w));
        }
      }
      out.setFrameBuffer(fb);
      out.writePixels(rows);
    }
  } catch (const std::exception& e) {
    throw IoError(fmt::format("cannot write AOV '{}': {}", path, e.what()));
  }
  file.commit();
}

}  // namespace rivulet::io
