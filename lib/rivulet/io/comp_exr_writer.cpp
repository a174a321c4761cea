// The comp frame's channel layout on the picture EXR writer. See comp_exr_writer.h.
#include "rivulet/io/comp_exr_writer.h"

#include <fmt/format.h>

#include "rivulet/core/error.h"

namespace rivulet::io {

namespace {

ExrChannelGroup rgba_group(const std::string& prefix, const Plate& image, bool alpha, bool half) {
  ExrChannelGroup g;
  for (const char* c : {"R", "G", "B", "A"}) {
    if (alpha || c[0] != 'A') g.names.push_back(prefix + c);
  }
  g.pixels = image.rgba.data();
  g.stride = 4;
  g.half = half;
  return g;
}

void check_layer(const std::string& path, const char* name, std::size_t values,
                 std::size_t expected) {
  if (values != expected) {
    throw IoError(fmt::format("cannot write '{}': the {} layer has {} values, expected {}", path,
                              name, values, expected));
  }
}

}  // namespace

void write_comp_exr(const std::string& path, const CompImages& images, const ExrMetadata& metadata,
                    const CompExrOptions& options) {
  if (!images.beauty) throw IoError(fmt::format("cannot write '{}': no beauty image", path));
  const Plate& beauty = *images.beauty;
  const std::size_t pixels =
      static_cast<std::size_t>(beauty.data_window.width()) * beauty.data_window.height();
  ExrImage image;
  image.display_window = beauty.display_window;
  image.data_window = beauty.data_window;
  image.metadata = metadata;
  image.compression = options.compression;
  check_layer(path, "beauty", beauty.rgba.size(), pixels * 4);
  image.groups.push_back(rgba_group("", beauty, options.alpha, options.half));
  if (images.drops) {
    check_layer(path, "drops", images.drops->rgba.size(), pixels * 4);
    image.groups.push_back(rgba_group("drops.", *images.drops, true, options.half));
  }
  if (images.trails) {
    check_layer(path, "trails", images.trails->rgba.size(), pixels * 4);
    image.groups.push_back(rgba_group("trails.", *images.trails, true, options.half));
  }
  std::vector<float> zeros;
  if (images.stmap) {
    check_layer(path, "stmap", images.stmap->size(), pixels * 2);
    image.groups.push_back({{"stmap.R", "stmap.G"}, images.stmap->data(), 2, false});
    zeros.assign(pixels, 0.0f);
    image.groups.push_back({{"stmap.B"}, zeros.data(), 1, false});
  }
  if (images.motion) {
    check_layer(path, "motion", images.motion->size(), pixels * 6);
    image.groups.push_back(
        {{"forward.u", "forward.v", "forward.A"}, images.motion->data(), 6, false});
    image.groups.push_back(
        {{"backward.u", "backward.v", "backward.A"}, images.motion->data() + 3, 6, false});
  }
  if (images.cryptomatte) {
    const int floats = images.cryptomatte_floats;
    if (floats <= 0 || floats % 4 != 0)
      throw IoError(fmt::format("cannot write '{}': {} Cryptomatte values a pixel", path, floats));
    check_layer(path, "Cryptomatte", images.cryptomatte->size(),
                pixels * static_cast<std::size_t>(floats));
    for (int g = 0; g < floats / 4; ++g) {
      const std::string layer = fmt::format("{}{:02d}.", images.cryptomatte_layer, g);
      image.groups.push_back({{layer + "R", layer + "G", layer + "B", layer + "A"},
                              images.cryptomatte->data() + g * 4,
                              floats,
                              false});
    }
  }
  write_exr_image(path, image);
}

}  // namespace rivulet::io
