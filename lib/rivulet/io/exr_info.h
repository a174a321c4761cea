/// @file exr_info.h
/// @brief What `rivulet info` says about an OpenEXR file: per part its windows, channels with
/// types, compression and every header attribute. Read with OpenEXR's Core header API
/// (openexr.h), which parses and validates headers without touching pixels, so damaged files
/// (the OpenEXR fuzz corpus) are refused with a message instead of crashing or allocating.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace rivulet::io {

/// The header of the EXR at `path` as JSON:
///   {"path", "format": "OpenEXR", "parts": [{"name", "storage", "dataWindow": {"min":[x,y],
///   "max":[x,y], "width", "height"}, "displayWindow": {...}, "compression", "channels":
///   [{"name", "type", "xSampling", "ySampling"}], "attributes": {name: {"type", "value"}}}]}
/// Throws IoError naming `path` when it is missing, not an EXR, or its header is damaged.
nlohmann::json exr_file_info(const std::string& path);

/// Name of an EXR compression as exrheader prints it in lower case ("zip", "piz", "dwaa").
std::string exr_compression_name(int compression);
/// The compression (Imf::Compression) of a name exr_compression_name() gives ("zip", "dwaa",
/// ...); throws UsageError naming `option`, the name and the valid names.
int parse_exr_compression(const std::string& name, const std::string& option);
/// Whether a compression changes pixel values (pxr24, b44, b44a, dwaa, dwab).
bool exr_compression_is_lossy(int compression);

}  // namespace rivulet::io
