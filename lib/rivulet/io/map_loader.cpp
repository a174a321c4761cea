// Texture maps through OpenImageIO's ImageInput (DESIGN.md "Simulation model", step 2: maps are
// read as code values, never colour-converted).
#include "rivulet/io/map_loader.h"

#include <cmath>
#include <filesystem>

#include <OpenImageIO/imageio.h>
#include <fmt/format.h>

#include "rivulet/core/error.h"

namespace rivulet::io {

namespace {
constexpr long long kMaxValues = 1LL << 30;
}

sim::Map2D load_map(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec))
    throw IoError(fmt::format("map '{}': file does not exist", path));
  if (!std::filesystem::is_regular_file(path, ec))
    throw IoError(fmt::format("map '{}': not a regular file", path));
  auto in = OIIO::ImageInput::open(path);
  if (!in) {
    std::string why = OIIO::geterror();
    if (why.empty()) why = "not an image OpenImageIO can read";
    throw IoError(fmt::format("map '{}': cannot open: {}", path, why));
  }
  const OIIO::ImageSpec& spec = in->spec();
  if (spec.deep) throw IoError(fmt::format("map '{}': deep images cannot be maps", path));
  if (spec.nchannels <= 0) throw IoError(fmt::format("map '{}': the image has no channels", path));
  const long long values =
      static_cast<long long>(spec.width) * spec.height * spec.depth * spec.nchannels;
  if (spec.width <= 0 || spec.height <= 0 || spec.depth != 1 || values > kMaxValues)
    throw IoError(
        fmt::format("map '{}': unusable size {}x{}x{}", path, spec.width, spec.height, spec.depth));
  sim::Map2D map;
  map.width = spec.width;
  map.height = spec.height;
  map.channels = spec.nchannels;
  map.values.resize(static_cast<std::size_t>(values));
  // Some readers (TIFF) report a truncated file only through the error text, not the result.
  const bool read =
      in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, map.values.data());
  if (!read || in->has_error()) {
    std::string why = in->geterror();
    if (why.empty()) why = "read failed";
    why = why.substr(0, why.find('\n'));
    throw IoError(
        fmt::format("map '{}': cannot read pixels (damaged or truncated?): {}", path, why));
  }
  for (float v : map.values)
    if (!std::isfinite(v))
      throw IoError(fmt::format("map '{}': holds NaN or infinite values", path));
  return map;
}

}  // namespace rivulet::io
