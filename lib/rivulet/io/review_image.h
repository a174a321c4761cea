/// @file review_image.h
/// @brief Review images (DESIGN.md "Compositing" step 8): a plate or comp frame cut to
/// its display window, optional burn-in text, and PNG/JPEG/TIFF/DPX output through OIIO's
/// ImageOutput, written atomically. The display/view transform itself is color::ColorSystem's.
///
///   auto image = io::display_window_image(plate);                  // RGBA over the format
///   colors.display_view(image.rgba.data(), image.width, image.height, 4, "ACEScg",
///                       "sRGB - Display", "ACES 1.0 - SDR Video");
///   io::burn_in(image, {"shot010  frame 1001"});
///   io::write_review_image("review.1001.jpg", image, {});
#pragma once

#include <string>
#include <vector>

#include "rivulet/io/plate.h"

namespace rivulet::io {

/// Interleaved float RGBA, `width`×`height`, rows top to bottom.
struct RgbaImage {
  int width = 0, height = 0;
  std::vector<float> rgba;
  float* pixel(int x, int y) { return &rgba[(std::size_t(y) * width + x) * 4]; }
  const float* pixel(int x, int y) const { return &rgba[(std::size_t(y) * width + x) * 4]; }
};

/// The plate over its display window: pixels outside the data window are black and
/// transparent; data outside the display window is cut off.
RgbaImage display_window_image(const Plate& plate);

/// The font burn-in uses: DejaVu Sans from Debian's fonts-dejavu-core, found by path or by
/// OIIO's font search; "" when none is found.
std::string burn_in_font();

/// Where burn-in text goes.
enum class TextCorner { BottomLeft, TopLeft };

/// Draws `lines` of white text with a dark shadow in a corner, sized to the image height.
/// Throws IoError when no font is found (naming the package to install).
void burn_in(RgbaImage& image, const std::vector<std::string>& lines,
             TextCorner corner = TextCorner::BottomLeft);

/// How a review image is written.
struct ReviewImageOptions {
  int bits = 0;  ///< 8, 10 (DPX), 16; 0: the format's usual depth (8 for PNG/JPEG, 16 for TIFF, 10
                 ///< for DPX)
  bool alpha = false;  ///< keep the alpha channel (PNG, TIFF, DPX)
  int jpeg_quality = 95;
  int png_compression_level = 6;         ///< zlib level 1 (fastest) to 9 (smallest)
  std::string colorspace;                ///< written as oiio:ColorSpace (the display's name)
  std::string description;               ///< ImageDescription, e.g. the command line
  std::vector<PlateAttribute> metadata;  ///< timeCode and framesPerSecond are written
};

/// The file formats review images may be written in, by extension (".png", ".jpg", ".jpeg",
/// ".tif", ".tiff", ".dpx"). Throws UsageError naming `path` for any other.
void check_review_format(const std::string& path);

/// UsageError when the format of `path` cannot hold `bits` per channel (0: the format's own):
/// JPEG holds 8, PNG and TIFF 8 or 16, DPX 8, 10 or 16. Written as asked, never silently other.
///   "--bits 16: JPEG 'r.0001.jpg' holds 8 bits per channel only"
void check_review_bits(const std::string& path, int bits);

/// Writes `image` to `path` through a temporary file renamed into place. Throws IoError.
void write_review_image(const std::string& path, const RgbaImage& image,
                        const ReviewImageOptions& options);

/// Resizes `image` to `width` pixels wide, keeping its aspect (OIIO resize; when shrinking, a
/// box filter as wide as the reduction).
RgbaImage resized(const RgbaImage& image, int width);

}  // namespace rivulet::io
