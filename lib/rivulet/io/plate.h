/// @file plate.h
/// @brief One frame of a live-action plate as the compositor consumes it (DESIGN.md
/// "Compositing" step 1): float RGBA over the data window, both windows, the file's
/// metadata as OpenEXR attributes that can be written back, and whether alpha is premultiplied.
#pragma once

#include <array>
#include <cstddef>
#include <memory>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include <OpenEXR/ImfAttribute.h>
#include <OpenEXR/ImfHeader.h>

namespace rivulet::io {

/// An integer pixel box, corners inclusive, y down (OpenEXR's Box2i convention).
struct PixelBox {
  int min_x = 0, min_y = 0, max_x = -1, max_y = -1;
  long width() const { return long(max_x) - min_x + 1; }
  long height() const { return long(max_y) - min_y + 1; }
  bool empty() const { return width() <= 0 || height() <= 0; }
  bool operator==(const PixelBox& o) const {
    return min_x == o.min_x && min_y == o.min_y && max_x == o.max_x && max_y == o.max_y;
  }
  bool operator!=(const PixelBox& o) const { return !(*this == o); }
};

/// "(min_x min_y) - (max_x max_y)", as exrheader prints boxes.
std::string to_string(const PixelBox& box);
inline void PrintTo(const PixelBox& box, std::ostream* os) {
  *os << to_string(box);
}

/// One metadata attribute of the plate, typed as OpenEXR types it (non-EXR plates have theirs
/// converted: timecode, frame rate, strings, numbers).
struct PlateAttribute {
  std::string name;
  std::shared_ptr<const Imf::Attribute> value;
};

/// CIE xy of red, green, blue and white from an EXR `chromaticities` attribute.
using PlateChromaticities = std::array<float, 8>;

/// A decoded plate frame.
struct Plate {
  std::string path;         ///< the file it came from
  int frame = 0;            ///< its frame number (0 for a single file)
  PixelBox data_window;     ///< where pixels exist
  PixelBox display_window;  ///< the frame (the "format")
  float pixel_aspect = 1.0f;
  /// Interleaved R, G, B, A floats over the data window, rows top to bottom:
  /// pixel (x, y) is at rgba[((y - data_window.min_y) * width + (x - data_window.min_x)) * 4].
  std::vector<float> rgba;
  bool has_alpha = false;                    ///< the file had an alpha channel (else A = 1)
  bool premultiplied = false;                ///< RGB is premultiplied by A (OpenEXR's convention)
  std::string view;                          ///< the view read ("" when the file has none)
  std::string layer;                         ///< the layer read ("" for the main RGBA)
  std::vector<std::string> source_channels;  ///< the file channels read as R, G, B, A
  /// Metadata to carry to outputs (timecode, framesPerSecond, camera attributes,
  /// chromaticities, ...); structural attributes (channels, windows, compression, tiles, views)
  /// are not in it.
  std::vector<PlateAttribute> metadata;
  std::optional<PlateChromaticities> chromaticities;
  /// Depth in metres over the data window, row by row like rgba, when PlateSelection::depth
  /// named a channel (exr_plate_reader.h); else empty. Non-finite values are kept.
  std::vector<float> depth;
  long nonfinite_replaced = 0;  ///< NaN/Inf sample values replaced while reading
  int exr_compression = -1;     ///< an EXR plate's compression (Imf::Compression), else -1

  float* pixel(int x, int y) {
    return &rgba[((std::size_t(y - data_window.min_y) * data_window.width()) +
                  std::size_t(x - data_window.min_x)) *
                 4];
  }
  const float* pixel(int x, int y) const { return const_cast<Plate*>(this)->pixel(x, y); }
  const PlateAttribute* find_attribute(const std::string& name) const;
};

/// Inserts the plate's metadata into an output header (existing attributes of the same name are
/// replaced). `include_chromaticities = false` leaves the plate's `chromaticities` out, for
/// outputs written in another colour space than the plate's.
void copy_metadata_to(const Plate& plate, Imf::Header& header, bool include_chromaticities);

}  // namespace rivulet::io
