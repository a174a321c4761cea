// Plate header validation before decoding (DESIGN.md "Errors and bad input"): OpenEXR Core header
// parse, then sizes, windows, channel names and part types checked against PlateLimits.
#include "rivulet/io/plate_header.h"

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <fstream>

#include <fmt/format.h>

#include "rivulet/core/error.h"
#include "rivulet/io/exr_core.h"

namespace rivulet::io {

namespace {

PixelBox to_box(const exr_attr_box2i_t& b) {
  return {b.min.x, b.min.y, b.max.x, b.max.y};
}

std::string describe(const PixelBox& b) {
  return fmt::format("({} {}) - ({} {})", b.min_x, b.min_y, b.max_x, b.max_y);
}

bool printable_name(const char* s, int length) {
  if (!s || length <= 0) return false;
  for (int i = 0; i < length; ++i) {
    const auto c = static_cast<unsigned char>(s[i]);
    if (c < 0x20 || c > 0x7e) return false;
  }
  return true;
}

void check(exr_result_t result, const char* what) {
  if (result == EXR_ERR_SUCCESS) return;
  throw IoError(fmt::format("damaged OpenEXR header: {}: {}", what, ExrCoreFile::error(result)));
}

}  // namespace

void validate_windows(const PixelBox& data_window, const PixelBox& display_window,
                      const PlateLimits& limits) {
  if (display_window.empty()) {
    throw IoError(fmt::format("display window {} is empty", describe(display_window)));
  }
  if (data_window.empty()) {
    throw IoError(fmt::format("data window {} is empty", describe(data_window)));
  }
  const double reach_x =
      std::max(limits.max_overscan * display_window.width(), double(limits.min_overscan_px));
  const double reach_y =
      std::max(limits.max_overscan * display_window.height(), double(limits.min_overscan_px));
  if (data_window.min_x < display_window.min_x - reach_x ||
      data_window.max_x > display_window.max_x + reach_x ||
      data_window.min_y < display_window.min_y - reach_y ||
      data_window.max_y > display_window.max_y + reach_y) {
    throw IoError(fmt::format(
        "data window {} ({}x{}) reaches too far outside display window {} ({}x{}); at most {} "
        "display size(s) (or {} pixels) of overscan are accepted",
        describe(data_window), data_window.width(), data_window.height(), describe(display_window),
        display_window.width(), display_window.height(), limits.max_overscan,
        limits.min_overscan_px));
  }
  for (const auto* box : {&data_window, &display_window}) {
    if (box->width() > limits.max_dimension || box->height() > limits.max_dimension) {
      throw IoError(fmt::format("{} window {} is {}x{} pixels, more than the {} allowed per side",
                                box == &data_window ? "data" : "display", describe(*box),
                                box->width(), box->height(), limits.max_dimension));
    }
  }
  const long pixels = data_window.width() * data_window.height();
  if (pixels > limits.max_pixels) {
    throw IoError(fmt::format("data window {} is {}x{} = {} pixels, over the budget of {} pixels",
                              describe(data_window), data_window.width(), data_window.height(),
                              pixels, limits.max_pixels));
  }
}

ExrFileInfo inspect_exr_header(const std::string& path, const PlateLimits& limits) {
  exr_context_initializer_t init = EXR_DEFAULT_CONTEXT_INITIALIZER;
  init.max_image_width = limits.max_dimension;
  init.max_image_height = limits.max_dimension;
  init.max_tile_width = limits.max_dimension;
  init.max_tile_height = limits.max_dimension;
  init.flags = EXR_CONTEXT_FLAG_STRICT_HEADER | EXR_CONTEXT_FLAG_DISABLE_CHUNK_RECONSTRUCTION;
  const ExrCoreFile core(path, init);
  check(core.result(), "reading the header");

  int part_count = 0;
  check(exr_get_count(core.get(), &part_count), "counting parts");
  if (part_count < 1 || part_count > limits.max_parts) {
    throw IoError(fmt::format("damaged OpenEXR header: {} parts (1 to {} accepted)", part_count,
                              limits.max_parts));
  }
  ExrFileInfo info;
  for (int p = 0; p < part_count; ++p) {
    ExrPartInfo part;
    const char* name = nullptr;
    if (exr_get_name(core.get(), p, &name) == EXR_ERR_SUCCESS && name) part.name = name;
    exr_storage_t storage = EXR_STORAGE_LAST_TYPE;
    check(exr_get_storage(core.get(), p, &storage), "reading the part type");
    part.tiled = storage == EXR_STORAGE_TILED || storage == EXR_STORAGE_DEEP_TILED;
    part.deep = storage == EXR_STORAGE_DEEP_SCANLINE || storage == EXR_STORAGE_DEEP_TILED;
    exr_attr_box2i_t dw, disp;
    check(exr_get_data_window(core.get(), p, &dw), "reading the data window");
    check(exr_get_display_window(core.get(), p, &disp), "reading the display window");
    part.data_window = to_box(dw);
    part.display_window = to_box(disp);
    with_context(fmt::format("part {}", p),
                 [&] { validate_windows(part.data_window, part.display_window, limits); });

    const exr_attr_chlist_t* channels = nullptr;
    check(exr_get_channels(core.get(), p, &channels), "reading the channel list");
    if (!channels || channels->num_channels < 1 || channels->num_channels > limits.max_channels) {
      throw IoError(fmt::format("part {}: {} channels (1 to {} accepted)", p,
                                channels ? channels->num_channels : 0, limits.max_channels));
    }
    for (int c = 0; c < channels->num_channels; ++c) {
      const auto& entry = channels->entries[c];
      const std::string channel_name = entry.name.str && entry.name.length > 0
                                           ? std::string(entry.name.str, entry.name.length)
                                           : std::string();
      if (!printable_name(entry.name.str, entry.name.length)) {
        throw IoError(fmt::format("part {}: channel name '{}' is not printable text", p,
                                  printable(channel_name)));
      }
      if (entry.pixel_type < EXR_PIXEL_UINT || entry.pixel_type >= EXR_PIXEL_LAST_TYPE) {
        throw IoError(fmt::format("part {}: channel '{}' has unknown pixel type {}", p,
                                  channel_name, int(entry.pixel_type)));
      }
      if (entry.x_sampling < 1 || entry.y_sampling < 1 || entry.x_sampling > 64 ||
          entry.y_sampling > 64) {
        throw IoError(fmt::format("part {}: channel '{}' has sampling {}x{}", p, channel_name,
                                  entry.x_sampling, entry.y_sampling));
      }
      part.channels.push_back(
          {channel_name, int(entry.pixel_type), entry.x_sampling, entry.y_sampling});
    }
    info.parts.push_back(std::move(part));
  }
  return info;
}

}  // namespace rivulet::io
