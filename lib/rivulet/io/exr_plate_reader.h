/// @file exr_plate_reader.h
/// @brief Plates from OpenEXR files, read with OpenEXR itself (not OIIO): multi-part files,
/// single-part multi-view files (OpenEXR's ImfMultiView.h naming: `left.R`, `forward.left.u`),
/// layers, luminance/chroma images, windows and metadata kept.
#pragma once

#include <string>
#include <vector>

#include "rivulet/io/plate.h"
#include "rivulet/io/plate_header.h"

namespace rivulet::io {

/// What to read out of a plate file.
struct PlateSelection {
  std::string layer;  ///< "" for the main RGBA; else e.g. "disparityL" or a part name
  std::string view;   ///< "" for the default view; else e.g. "left"
  std::string depth;  ///< a channel of depth in metres to read too (--plate-depth); "" none
};

/// The views and layers a plate offers, for messages and `rivulet info`.
struct PlateContents {
  std::vector<std::string> views;   ///< empty when the file has no views
  std::vector<std::string> layers;  ///< of the default view; "" stands for the main RGBA
};

/// Reads one EXR plate (and the depth channel when one is selected, from the part the colour
/// comes from; in a multi-view file its name without the view). The header has already passed
/// inspect_exr_header(). Throws IoError (without the file name) when the layer, view or depth
/// channel does not exist (listing those that do) or the pixels do not decode. Non-finite values
/// are left as they are (read_plate replaces them).
Plate read_exr_plate(const std::string& path, const ExrFileInfo& header,
                     const PlateSelection& selection);

/// The views and layers of an EXR file.
PlateContents exr_plate_contents(const std::string& path);

}  // namespace rivulet::io
