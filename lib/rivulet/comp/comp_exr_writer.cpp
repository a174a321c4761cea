// The comp's EXR output through OpenEXR, atomically. See comp_exr_writer.h.
#include "rivulet/comp/comp_exr_writer.h"

#include <thread>
#include <vector>

#include <Imath/half.h>
#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfOutputFile.h>
#include <OpenEXR/ImfThreading.h>
#include <fmt/format.h>
#include <oneapi/tbb/blocked_range.h>
#include <oneapi/tbb/parallel_for.h>

#include "rivulet/core/atomic_file.h"
#include "rivulet/core/error.h"

namespace rivulet::comp {

namespace {

Imath::Box2i box(const io::PixelBox& w) {
  return Imath::Box2i({w.min_x, w.min_y}, {w.max_x, w.max_y});
}

// OpenEXR writes a channel only from a slice of its own type: half channels are converted here
// (in parallel) into `halves`, which must outlive the write.
void add_rgba(Imf::Header& header, Imf::FrameBuffer& fb, const std::string& prefix,
              const io::Plate& image, bool alpha, bool as_half,
              std::vector<std::vector<Imath::half>>& halves) {
  static const char* kNames[4] = {"R", "G", "B", "A"};
  const Imath::Box2i dw = box(image.data_window);
  const int channels = alpha ? 4 : 3;
  if (!as_half) {
    for (int c = 0; c < channels; ++c) {
      const std::string name = prefix + kNames[c];
      header.channels().insert(name, Imf::Channel(Imf::FLOAT));
      fb.insert(name, Imf::Slice::Make(Imf::FLOAT, image.rgba.data() + c, dw, 4 * sizeof(float),
                                       4 * sizeof(float) * box_width(image.data_window)));
    }
    return;
  }
  halves.emplace_back(image.rgba.size() / 4 * channels);
  std::vector<Imath::half>& h = halves.back();
  const std::size_t n = image.rgba.size() / 4;
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 4096),
                    [&](const tbb::blocked_range<std::size_t>& r) {
                      for (std::size_t i = r.begin(); i < r.end(); ++i) {
                        for (int c = 0; c < channels; ++c) {
                          h[i * channels + c] = Imath::half(image.rgba[i * 4 + c]);
                        }
                      }
                    });
  for (int c = 0; c < channels; ++c) {
    const std::string name = prefix + kNames[c];
    header.channels().insert(name, Imf::Channel(Imf::HALF));
    fb.insert(name,
              Imf::Slice::Make(Imf::HALF, h.data() + c, dw, channels * sizeof(Imath::half),
                               channels * sizeof(Imath::half) * box_width(image.data_window)));
  }
}

}  // namespace

void write_comp_exr(const std::string& path, const CompResult& result, const LayerSet& layers,
                    Imf::Header header, const CompExrOptions& options) {
  const io::Plate& beauty = result.beauty;
  header.displayWindow() = box(beauty.display_window);
  header.dataWindow() = box(beauty.data_window);
  header.compression() = options.compression;
  Imf::FrameBuffer fb;
  std::vector<std::vector<Imath::half>> halves;
  halves.reserve(3);
  add_rgba(header, fb, "", beauty, options.alpha, options.half, halves);
  if (layers.drops) add_rgba(header, fb, "drops.", result.drops, true, options.half, halves);
  if (layers.trails) add_rgba(header, fb, "trails.", result.trails, true, options.half, halves);
  if (layers.stmap) {
    const Imath::Box2i dw = box(beauty.data_window);
    for (int c = 0; c < 2; ++c) {
      const std::string name = c == 0 ? "stmap.R" : "stmap.G";
      header.channels().insert(name, Imf::Channel(Imf::FLOAT));
      fb.insert(name, Imf::Slice::Make(Imf::FLOAT, result.stmap.data() + c, dw, 2 * sizeof(float),
                                       2 * sizeof(float) * box_width(beauty.data_window)));
    }
  }
  const int threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  if (Imf::globalThreadCount() != threads) Imf::setGlobalThreadCount(threads);
  core::AtomicFile file(path);
  try {
    Imf::OutputFile out(file.temp_path().c_str(), header);
    out.setFrameBuffer(fb);
    out.writePixels(box_height(beauty.data_window));
  } catch (const std::exception& e) {
    throw IoError(fmt::format("writing '{}': {}", path, e.what()));
  }
  file.commit();
}

}  // namespace rivulet::comp
