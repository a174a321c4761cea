// The test host's images: a HostBuffer's pixel layout (bottom-up rows, as OFX addresses them)
// and its conversion from and to the top-down images the comparisons read. See ofx_test_host.h.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

#include "ofx_test_host.h"

namespace rivulet::ofx::testing {

int HostBuffer::bytes_per_sample() const {
  return depth == kOfxBitDepthFloat ? 4 : depth == kOfxBitDepthShort ? 2 : 1;
}
int HostBuffer::row_bytes() const {
  return (bounds.x2 - bounds.x1) * components * bytes_per_sample();
}
HostBuffer HostBuffer::make(const OfxRectI& bounds, const std::string& depth, int components) {
  HostBuffer b;
  b.bounds = bounds;
  b.depth = depth;
  b.components = components;
  b.bytes.assign(static_cast<std::size_t>(b.row_bytes()) * (bounds.y2 - bounds.y1), 0);
  return b;
}
float HostBuffer::at(int x, int y, int k) const {
  const unsigned char* p =
      bytes.data() + static_cast<std::size_t>(y - bounds.y1) * row_bytes() +
      static_cast<std::size_t>((x - bounds.x1) * components + k) * bytes_per_sample();
  if (depth == kOfxBitDepthFloat) {
    float v;
    std::memcpy(&v, p, 4);
    return v;
  }
  if (depth == kOfxBitDepthShort) {
    std::uint16_t v;
    std::memcpy(&v, p, 2);
    return v / 65535.0f;
  }
  return *p / 255.0f;
}
void HostBuffer::set(int x, int y, int k, float v) {
  unsigned char* p =
      bytes.data() + static_cast<std::size_t>(y - bounds.y1) * row_bytes() +
      static_cast<std::size_t>((x - bounds.x1) * components + k) * bytes_per_sample();
  if (depth == kOfxBitDepthFloat) {
    std::memcpy(p, &v, 4);
  } else if (depth == kOfxBitDepthShort) {
    const auto s = static_cast<std::uint16_t>(std::lround(std::clamp(v, 0.0f, 1.0f) * 65535));
    std::memcpy(p, &s, 2);
  } else {
    *p = static_cast<unsigned char>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255));
  }
}

HostBuffer to_host(const TopDownImage& image, const std::string& depth) {
  HostBuffer b = HostBuffer::make({0, 0, image.width, image.height}, depth, 4);
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      for (int k = 0; k < 4; ++k) b.set(x, image.height - 1 - y, k, image.px(x, y)[k]);
    }
  }
  return b;
}

TopDownImage to_top_down(const HostBuffer& buffer) {
  TopDownImage img;
  img.width = buffer.bounds.x2 - buffer.bounds.x1;
  img.height = buffer.bounds.y2 - buffer.bounds.y1;
  img.rgba.assign(static_cast<std::size_t>(img.width) * img.height * 4, 0.0f);
  for (int y = 0; y < img.height; ++y) {
    for (int x = 0; x < img.width; ++x) {
      for (int k = 0; k < buffer.components; ++k) {
        img.px(x, y)[buffer.components == 1 ? 3 : k] =
            buffer.at(buffer.bounds.x1 + x, buffer.bounds.y2 - 1 - y, k);
      }
    }
  }
  return img;
}

}  // namespace rivulet::ofx::testing
