/// @file host_image.h
/// @brief Images in the host's memory (OpenFX 1.4 "Image Effect Images": bottom-up rows from
/// the bounds' (x1, y1), any row stride, 8-bit, 16-bit or float RGBA or Alpha components) read
/// into rivulet's top-down float plates and written back. The frame is the Source clip's
/// region of definition in pixels of the render scale; the plate's display window is that frame
/// with its first row at the top.
#pragma once

#include <string>

#include "ofx_api.h"
#include "rivulet/io/plate.h"

namespace rivulet::ofx {

/// One image fetched from a clip, released on destruction.
class HostImage {
 public:
  /// Fetches the clip's image at `time` (the host's default region when `region` is null).
  /// Throws OfxCallError when the host gives none.
  HostImage(OfxImageClipHandle clip, OfxTime time, const OfxRectD* region = nullptr);
  ~HostImage();
  HostImage(const HostImage&) = delete;
  HostImage& operator=(const HostImage&) = delete;

  OfxRectI bounds{0, 0, 0, 0};  ///< pixels present, x2 and y2 exclusive
  void* data = nullptr;         ///< pixel (bounds.x1, bounds.y1)
  int row_bytes = 0;
  std::string depth;   ///< kOfxBitDepthByte | Short | Float
  int components = 4;  ///< 4 (RGBA) or 1 (Alpha)
  std::string premultiplication;

  /// Address of pixel (x, y) (host pixel coordinates, inside bounds).
  void* pixel(int x, int y) const;

 private:
  OfxPropertySetHandle handle_ = nullptr;
};

/// The frame, in pixels of the render scale, from a region of definition in canonical
/// coordinates: x divided by the pixel aspect ratio, both axes times the render scale.
OfxRectI frame_in_pixels(const OfxRectD& rod_canonical, double scale_x, double scale_y,
                         double pixel_aspect);

/// The image as a plate over `frame` (display window (0,0)-(w-1,h-1), top row first), its data
/// window the image's bounds inside the frame; Alpha images fill A and leave RGB at 0.
io::Plate to_plate(const HostImage& image, const OfxRectI& frame);

/// Writes `plate` (laid out over `frame` as to_plate lays it) into the output image over
/// `window` (host pixel coordinates); pixels outside the plate's data window are transparent
/// black. Integer depths are clamped to 0..1 and rounded.
void write_plate(const io::Plate& plate, const OfxRectI& frame, const OfxRectI& window,
                 const HostImage& output);

}  // namespace rivulet::ofx
