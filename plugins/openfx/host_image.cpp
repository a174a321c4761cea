// Host images to and from rivulet plates. See host_image.h.
#include "host_image.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include <fmt/format.h>

#include "host_suites.h"
#include "rivulet/core/error.h"

namespace rivulet::ofx {

HostImage::HostImage(OfxImageClipHandle clip, OfxTime time, const OfxRectD* region) {
  check(suites().effect->clipGetImage(clip, time, region, &handle_), "clipGetImage");
  if (!handle_) throw OfxCallError("the host gave no image", kOfxStatFailed);
  const Props p(handle_);
  data = p.get_pointer(kOfxImagePropData);
  p.get_ints(kOfxImagePropBounds, &bounds.x1, 4);
  row_bytes = p.get_int(kOfxImagePropRowBytes);
  depth = p.get_string(kOfxImageEffectPropPixelDepth);
  const std::string comps = p.get_string(kOfxImageEffectPropComponents);
  premultiplication = p.string_or(kOfxImageEffectPropPreMultiplication, kOfxImagePreMultiplied);
  if (comps == kOfxImageComponentAlpha) {
    components = 1;
  } else if (comps != kOfxImageComponentRGBA) {
    suites().effect->clipReleaseImage(handle_);
    throw ValueError(fmt::format("image components {} are not supported (RGBA or Alpha)", comps));
  }
  if (depth != kOfxBitDepthByte && depth != kOfxBitDepthShort && depth != kOfxBitDepthFloat) {
    suites().effect->clipReleaseImage(handle_);
    throw ValueError(
        fmt::format("pixel depth {} is not supported (8-bit, 16-bit or float)", depth));
  }
}

HostImage::~HostImage() {
  if (handle_) suites().effect->clipReleaseImage(handle_);
}

void* HostImage::pixel(int x, int y) const {
  const int bytes = depth == kOfxBitDepthFloat ? 4 : depth == kOfxBitDepthShort ? 2 : 1;
  return static_cast<char*>(data) + static_cast<std::ptrdiff_t>(y - bounds.y1) * row_bytes +
         static_cast<std::ptrdiff_t>(x - bounds.x1) * components * bytes;
}

OfxRectI frame_in_pixels(const OfxRectD& rod, double scale_x, double scale_y, double pixel_aspect) {
  const double sx = scale_x / (pixel_aspect > 0 ? pixel_aspect : 1.0);
  // A small tolerance so that 1919.9999 from a canonical round trip stays 1920.
  auto lo = [](double v) { return static_cast<int>(std::floor(v + 1e-6)); };
  auto hi = [](double v) { return static_cast<int>(std::ceil(v - 1e-6)); };
  return {lo(rod.x1 * sx), lo(rod.y1 * scale_y), hi(rod.x2 * sx), hi(rod.y2 * scale_y)};
}

namespace {

float read_sample(const void* p, const std::string& depth, int k) {
  if (depth == kOfxBitDepthFloat) return static_cast<const float*>(p)[k];
  if (depth == kOfxBitDepthShort) return static_cast<const std::uint16_t*>(p)[k] / 65535.0f;
  return static_cast<const std::uint8_t*>(p)[k] / 255.0f;
}

void write_sample(void* p, const std::string& depth, int k, float v) {
  if (depth == kOfxBitDepthFloat) {
    static_cast<float*>(p)[k] = v;
    return;
  }
  const float c = std::isfinite(v) ? std::clamp(v, 0.0f, 1.0f) : 0.0f;
  if (depth == kOfxBitDepthShort) {
    static_cast<std::uint16_t*>(p)[k] = static_cast<std::uint16_t>(std::lround(c * 65535.0f));
  } else {
    static_cast<std::uint8_t*>(p)[k] = static_cast<std::uint8_t>(std::lround(c * 255.0f));
  }
}

}  // namespace

io::Plate to_plate(const HostImage& image, const OfxRectI& frame) {
  io::Plate plate;
  const int w = frame.x2 - frame.x1, h = frame.y2 - frame.y1;
  plate.display_window = {0, 0, w - 1, h - 1};
  // Host row y is plate row frame.y2 - 1 - y.
  const int x1 = std::max(image.bounds.x1, frame.x1), x2 = std::min(image.bounds.x2, frame.x2);
  const int y1 = std::max(image.bounds.y1, frame.y1), y2 = std::min(image.bounds.y2, frame.y2);
  plate.data_window = {x1 - frame.x1, frame.y2 - y2, x2 - 1 - frame.x1, frame.y2 - 1 - y1};
  plate.has_alpha = image.premultiplication != kOfxImageOpaque;
  plate.premultiplied = image.premultiplication != kOfxImageUnPreMultiplied;
  if (plate.data_window.empty()) {
    plate.data_window = {0, 0, -1, -1};
    return plate;
  }
  plate.rgba.assign(
      static_cast<std::size_t>(plate.data_window.width()) * plate.data_window.height() * 4, 0.0f);
  for (int y = y1; y < y2; ++y) {
    for (int x = x1; x < x2; ++x) {
      const void* src = image.pixel(x, y);
      float* dst = plate.pixel(x - frame.x1, frame.y2 - 1 - y);
      if (image.components == 1) {
        dst[3] = read_sample(src, image.depth, 0);
      } else {
        for (int k = 0; k < 4; ++k) dst[k] = read_sample(src, image.depth, k);
      }
    }
  }
  return plate;
}

void write_plate(const io::Plate& plate, const OfxRectI& frame, const OfxRectI& window,
                 const HostImage& output) {
  const int x1 = std::max(window.x1, output.bounds.x1), x2 = std::min(window.x2, output.bounds.x2);
  const int y1 = std::max(window.y1, output.bounds.y1), y2 = std::min(window.y2, output.bounds.y2);
  static const float kZero[4] = {0, 0, 0, 0};
  for (int y = y1; y < y2; ++y) {
    for (int x = x1; x < x2; ++x) {
      const int px = x - frame.x1, py = frame.y2 - 1 - y;
      const io::PixelBox& d = plate.data_window;
      const bool inside = px >= d.min_x && px <= d.max_x && py >= d.min_y && py <= d.max_y;
      const float* src = inside ? plate.pixel(px, py) : kZero;
      void* dst = output.pixel(x, y);
      if (output.components == 1) {
        write_sample(dst, output.depth, 0, src[3]);
      } else {
        for (int k = 0; k < 4; ++k) write_sample(dst, output.depth, k, src[k]);
      }
    }
  }
}

}  // namespace rivulet::ofx
