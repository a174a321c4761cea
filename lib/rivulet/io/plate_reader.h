/// @file plate_reader.h
/// @brief Reading one plate file, whatever its format (DESIGN.md "Compositing" step 1): OpenEXR
/// through OpenEXR, everything else through OIIO's ImageInput. Headers are validated before
/// decoding; every failure, whatever the library threw, becomes one IoError line that names the
/// file; NaN and Inf samples are replaced and counted.
///
///   io::PlateReadOptions options;
///   options.selection.view = "left";
///   io::Plate plate = io::read_plate("beach.0001.exr", options);
///   // plate.rgba: float RGBA over plate.data_window; plate.metadata to write back.
#pragma once

#include <string>

#include "rivulet/io/exr_plate_reader.h"
#include "rivulet/io/plate.h"
#include "rivulet/io/plate_header.h"

namespace rivulet::io {

struct PlateReadOptions {
  PlateSelection selection;  ///< --plate-layer, --plate-view
  PlateLimits limits;
};

/// Reads a plate. Throws IoError "plate 'PATH': ..." (one line) on any failure.
Plate read_plate(const std::string& path, const PlateReadOptions& options = {});

/// Validates a plate's header without decoding pixels (for `rivulet info` and early checks);
/// returns its windows. Throws IoError "plate 'PATH': ..." like read_plate.
struct PlateHeaderSummary {
  std::string format;  ///< "openexr", or OIIO's format name
  PixelBox data_window, display_window;
  std::vector<std::string> channels;  ///< of the first part / subimage
  PlateContents contents;             ///< views and layers (EXR)
};
PlateHeaderSummary read_plate_header(const std::string& path, const PlateLimits& limits = {});

/// Replaces NaN by 0 and ±Inf by ±65504 (the largest half) in place; returns how many values
/// were replaced.
long replace_nonfinite(std::vector<float>& values);

}  // namespace rivulet::io
