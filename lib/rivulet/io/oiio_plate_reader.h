/// @file oiio_plate_reader.h
/// @brief Plates in any format OpenImageIO reads other than OpenEXR (DPX, TIFF, PNG, JPEG, ...),
/// read through a plain ImageInput (never ImageCache or a file-backed ImageBuf) after the
/// spec has passed the same window and size checks as EXR headers.
#pragma once

#include <string>

#include "rivulet/io/plate.h"
#include "rivulet/io/plate_header.h"

namespace rivulet::io {

/// Reads subimage 0 as RGBA (grey and grey+alpha images are spread to RGB). Metadata:
/// `smpte:TimeCode` becomes `timeCode`, `FramesPerSecond` and `dpx:FrameRate` become
/// `framesPerSecond`, other
/// string/int/float attributes keep their names. Throws IoError (without the file name).
Plate read_oiio_plate(const std::string& path, const PlateLimits& limits);

}  // namespace rivulet::io
