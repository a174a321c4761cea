/// @file aov_writer.h
/// @brief Writes one frame of AOVs as a multi-channel scanline OpenEXR (DESIGN.md "Per-frame
/// outputs"): Nuke channel names, HALF except thickness.Y and mass.Y (FLOAT), lossless compression
/// only, display window = data window = the raster, the AovHeader as attributes; atomically.
#pragma once

#include <string>

#include "rivulet/field/aov_frame.h"
#include "rivulet/io/aov_header.h"

namespace rivulet::io {

/// The lossless OpenEXR compressions allowed for AOVs.
enum class AovCompression { Zip, Zips, Piz, Rle, None };

/// Parses "zip", "zips", "piz", "rle", "none". Lossy names (dwaa, dwab, b44, b44a, pxr24) are
/// refused with the reason; anything else lists the valid names. Throws UsageError.
AovCompression parse_aov_compression(const std::string& name);
const char* aov_compression_name(AovCompression c);

/// True for the channels stored as 32-bit float (thickness.Y, mass.Y); the rest are half.
bool aov_channel_is_float(field::AovChannel c);

/// Writes `frame` to `path` (through core::AtomicFile). Throws IoError naming the file.
void write_aov_exr(const std::string& path, const field::AovFrame& frame, const AovHeader& header,
                   AovCompression compression = AovCompression::Zip);

}  // namespace rivulet::io
