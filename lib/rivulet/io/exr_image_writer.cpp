// The picture EXR writer, OpenEXR's scanline API. See exr_image_writer.h.
#include "rivulet/io/exr_image_writer.h"

#include <cmath>
#include <vector>

#include <Imath/half.h>
#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfChromaticitiesAttribute.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfFramesPerSecond.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfIntAttribute.h>
#include <OpenEXR/ImfOutputFile.h>
#include <OpenEXR/ImfStandardAttributes.h>
#include <OpenEXR/ImfStringAttribute.h>
#include <fmt/format.h>
#include <oneapi/tbb/blocked_range.h>
#include <oneapi/tbb/parallel_for.h>

#include "rivulet/core/atomic_file.h"
#include "rivulet/core/error.h"
#include "rivulet/io/exr_threads.h"

namespace rivulet::io {

namespace {

Imath::Box2i to_box(const PixelBox& w) {
  return Imath::Box2i({w.min_x, w.min_y}, {w.max_x, w.max_y});
}

void check_image(const std::string& path, const ExrImage& image) {
  if (image.data_window.empty() || image.display_window.empty()) {
    throw IoError(fmt::format("cannot write '{}': empty window (data {}, display {})", path,
                              to_string(image.data_window), to_string(image.display_window)));
  }
  for (const ExrChannelGroup& g : image.groups) {
    if (!g.pixels || g.names.empty() || g.stride < static_cast<int>(g.names.size())) {
      throw IoError(
          fmt::format("cannot write '{}': channels {}... have no pixels or a stride "
                      "of {} for {} channels",
                      path, g.names.empty() ? "" : g.names.front(), g.stride, g.names.size()));
    }
  }
}

void add_metadata(Imf::Header& header, const ExrMetadata& m) {
  if (m.carried_from) copy_metadata_to(*m.carried_from, header, m.carry_chromaticities);
  if (m.chromaticities) {
    const PlateChromaticities& xy = *m.chromaticities;
    Imf::addChromaticities(header, Imf::Chromaticities({xy[0], xy[1]}, {xy[2], xy[3]},
                                                       {xy[4], xy[5]}, {xy[6], xy[7]}));
  }
  if (m.fps) {
    Imf::addFramesPerSecond(header,
                            Imf::Rational(static_cast<int>(std::lround(*m.fps * 1000)), 1000));
  }
  for (const auto& [name, value] : m.strings) header.insert(name, Imf::StringAttribute(value));
  for (const auto& [name, value] : m.ints) header.insert(name, Imf::IntAttribute(value));
}

// OpenEXR writes a channel only from a slice of its own type: a half group is converted here
// (in parallel) into `halves`, which must outlive the write.
void add_group(Imf::Header& header, Imf::FrameBuffer& fb, const ExrChannelGroup& g,
               const PixelBox& window, std::vector<std::vector<Imath::half>>& halves) {
  const Imath::Box2i dw = to_box(window);
  const std::size_t pixels = static_cast<std::size_t>(window.width()) * window.height();
  const std::size_t n = g.names.size(), stride = static_cast<std::size_t>(g.stride);
  const std::size_t row = static_cast<std::size_t>(window.width());
  if (!g.half) {
    for (std::size_t c = 0; c < n; ++c) {
      header.channels().insert(g.names[c], Imf::Channel(Imf::FLOAT));
      fb.insert(g.names[c], Imf::Slice::Make(Imf::FLOAT, g.pixels + c, dw, stride * sizeof(float),
                                             stride * sizeof(float) * row));
    }
    return;
  }
  halves.emplace_back(pixels * n);
  std::vector<Imath::half>& h = halves.back();
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, pixels, 4096),
                    [&](const tbb::blocked_range<std::size_t>& r) {
                      for (std::size_t i = r.begin(); i < r.end(); ++i) {
                        for (std::size_t c = 0; c < n; ++c) {
                          h[i * n + c] = Imath::half(g.pixels[i * stride + c]);
                        }
                      }
                    });
  for (std::size_t c = 0; c < n; ++c) {
    header.channels().insert(g.names[c], Imf::Channel(Imf::HALF));
    fb.insert(g.names[c], Imf::Slice::Make(Imf::HALF, h.data() + c, dw, n * sizeof(Imath::half),
                                           n * sizeof(Imath::half) * row));
  }
}

}  // namespace

void write_exr_image(const std::string& path, const ExrImage& image) {
  check_image(path, image);
  core::AtomicFile file(path);
  try {
    Imf::Header header;
    add_metadata(header, image.metadata);
    header.displayWindow() = to_box(image.display_window);
    header.dataWindow() = to_box(image.data_window);
    header.compression() = image.compression < 0 ? Imf::ZIP_COMPRESSION
                                                 : static_cast<Imf::Compression>(image.compression);
    Imf::FrameBuffer fb;
    std::vector<std::vector<Imath::half>> halves;
    halves.reserve(image.groups.size());  // the slices point into them: no reallocation
    for (const ExrChannelGroup& g : image.groups)
      add_group(header, fb, g, image.data_window, halves);
    Imf::OutputFile out(file.temp_path().c_str(), header, exr_thread_count());
    out.setFrameBuffer(fb);
    out.writePixels(static_cast<int>(image.data_window.height()));
  } catch (const std::exception& e) {
    throw IoError(fmt::format("writing '{}': {}", path, e.what()));
  }
  file.commit();
}

}  // namespace rivulet::io
