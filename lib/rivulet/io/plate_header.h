/// @file plate_header.h
/// @brief Header validation of plate files before anything is decoded (DESIGN.md "Errors and bad
/// input"). OpenEXR headers are read with OpenEXR's Core C library, which allocates nothing
/// large while parsing; then windows, channel names, sampling, part types and sizes are checked
/// against limits, so an absurd size is refused with the size in the message before any pixel
/// buffer exists.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "rivulet/io/plate.h"

namespace rivulet::io {

/// What a plate may claim before it is refused.
struct PlateLimits {
  long max_pixels = 1L << 26;   ///< data-window pixels (67 M: 8K × 8K), 1 GiB as float RGBA
  int max_dimension = 1 << 16;  ///< width or height of either window
  int max_channels = 1024;
  int max_parts = 1024;
  /// How far the data window may reach outside the display window (overscan), in display
  /// widths/heights, but never less than min_overscan_px; beyond it the header is taken to be
  /// damaged.
  double max_overscan = 2.0;
  int min_overscan_px = 4096;
};

/// One channel of an EXR part.
struct ExrChannelInfo {
  std::string name;
  int pixel_type = 0;  ///< 0 uint, 1 half, 2 float (OpenEXR's PixelType)
  int x_sampling = 1, y_sampling = 1;
};

/// One part of an EXR file, as its header says.
struct ExrPartInfo {
  std::string name;
  bool tiled = false;
  bool deep = false;
  PixelBox data_window, display_window;
  std::vector<ExrChannelInfo> channels;
};

/// The validated header of an EXR file.
struct ExrFileInfo {
  std::vector<ExrPartInfo> parts;
};

/// Reads and validates every part header of an EXR file. Throws IoError describing what is
/// wrong (without the file name; callers add it as context).
ExrFileInfo inspect_exr_header(const std::string& path, const PlateLimits& limits);

/// Checks windows against the limits (shared by the EXR and OIIO readers). Throws IoError.
void validate_windows(const PixelBox& data_window, const PixelBox& display_window,
                      const PlateLimits& limits);

}  // namespace rivulet::io
