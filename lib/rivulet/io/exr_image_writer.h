/// @file exr_image_writer.h
/// @brief Writes a picture (float RGB or RGBA planes and layers of them) as a scanline OpenEXR,
/// atomically (core/atomic_file.h): the one path for rivulet's image outputs, the comp's frames
/// (comp_exr_writer.h) and the demo's plate. ZIP compression unless another is named; each group of
/// channels as half or float; the display and data windows given; header metadata carried from a
/// plate or named. AOVs, which are data with their own channel set, have aov_writer.h.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "rivulet/io/plate.h"

namespace rivulet::io {

/// Channels taken from one buffer of interleaved floats over the image's data window.
struct ExrChannelGroup {
  std::vector<std::string> names;  ///< the file's channel names, in the buffer's order
  const float* pixels = nullptr;   ///< rows top to bottom, `stride` floats per pixel
  int stride = 0;                  ///< floats per pixel in `pixels` (at least names.size())
  bool half = true;                ///< stored as 16-bit half, else as 32-bit float
};

/// Header attributes besides the structural ones (windows, channels, compression).
struct ExrMetadata {
  const Plate* carried_from = nullptr;  ///< a plate whose metadata is written back (plate.h)
  bool carry_chromaticities = true;     ///< with the plate's `chromaticities`
  std::optional<PlateChromaticities> chromaticities;  ///< CIE xy of R, G, B and white
  std::optional<double> fps;  ///< `framesPerSecond`, as the rational round(fps * 1000) / 1000
  std::vector<std::pair<std::string, std::string>> strings;  ///< string attributes
  std::vector<std::pair<std::string, int>> ints;             ///< int attributes
};

/// What to write.
struct ExrImage {
  PixelBox display_window;
  PixelBox data_window;  ///< every group's buffer covers it
  std::vector<ExrChannelGroup> groups;
  ExrMetadata metadata;  ///< written first: a named attribute replaces a carried one
  int compression = -1;  ///< Imf::Compression; -1: ZIP
};

/// Writes `image` to `path` through a temporary file renamed at the end. Throws IoError naming
/// the path when the image is inconsistent or the file cannot be written.
void write_exr_image(const std::string& path, const ExrImage& image);

}  // namespace rivulet::io
