// Multi-channel AOV EXR writer, OpenEXR scanline API (DESIGN.md "Per-frame outputs").
#include "rivulet/io/aov_writer.h"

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
#include <OpenEXR/ImfThreading.h>
#include <OpenEXR/ImfVecAttribute.h>
#include <fmt/format.h>
#include <tbb/blocked_range.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>

#include "rivulet/core/atomic_file.h"
#include "rivulet/core/error.h"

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
  return c == field::AovChannel::Thickness || c == field::AovChannel::Mass;
}

namespace {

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
    h.insert(kAttrDropsSide, Imf::StringAttribute(drops_side_name(header.drops_side)));
    h.insert(kAttrGlassThickness,
             Imf::FloatAttribute(static_cast<float>(header.glass_thickness_m)));
    h.insert(kAttrVersion, Imf::StringAttribute(header.version));
    h.insert(kAttrConfigHash, Imf::StringAttribute(header.config_hash));
    h.insert(kAttrCommandLine, Imf::StringAttribute(header.command_line));

    // OpenEXR converts pixel types only when reading, so the half channels are converted here.
    std::vector<std::vector<half>> halves(field::kAovChannelCount);
    Imf::FrameBuffer fb;
    for (std::size_t c = 0; c < field::kAovChannelCount; ++c) {
      const auto ch = static_cast<field::AovChannel>(c);
      const bool is_float = aov_channel_is_float(ch);
      h.channels().insert(field::kAovChannelNames[c],
                          Imf::Channel(is_float ? Imf::FLOAT : Imf::HALF));
      char* base;
      if (is_float) {
        base = reinterpret_cast<char*>(const_cast<float*>(frame.planes[c].data()));
      } else {
        halves[c].resize(n);
        base = reinterpret_cast<char*>(halves[c].data());
      }
      const std::size_t size = is_float ? sizeof(float) : sizeof(half);
      fb.insert(field::kAovChannelNames[c],
                Imf::Slice(is_float ? Imf::FLOAT : Imf::HALF, base, size,
                           size * static_cast<std::size_t>(frame.width)));
    }
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 16384),
                      [&](const tbb::blocked_range<std::size_t>& r) {
                        for (std::size_t c = 0; c < field::kAovChannelCount; ++c) {
                          if (halves[c].empty()) continue;
                          const float* src = frame.planes[c].data();
                          half* dst = halves[c].data();
                          for (std::size_t k = r.begin(); k != r.end(); ++k) dst[k] = half(src[k]);
                        }
                      });
    const int threads = static_cast<int>(
        tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism));
    if (Imf::globalThreadCount() != threads) Imf::setGlobalThreadCount(threads);
    Imf::OutputFile out(file.temp_path().c_str(), h, threads);
    out.setFrameBuffer(fb);
    out.writePixels(frame.height);
  } catch (const std::exception& e) {
    throw IoError(fmt::format("cannot write AOV '{}': {}", path, e.what()));
  }
  file.commit();
}

}  // namespace rivulet::io
