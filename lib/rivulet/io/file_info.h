/// @file file_info.h
/// @brief `rivulet info`'s dispatch: tells an OpenEXR image, an OpenVDB volume and a YAML config
/// apart by their first bytes (or, for YAML, the extension), reports each (exr_info.h,
/// vdb_info.h, or the config resolved against sim::sim_schema()), and prints a report as text.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace rivulet::io {

enum class FileKind { Exr, Vdb, Config, Unknown };

/// The kind of the file at `path` from its magic number (EXR 76 2f 31 01, VDB "\x20BDV") or its
/// extension (.yaml, .yml). Throws IoError naming `path` when it is missing, a folder, or
/// cannot be opened.
FileKind sniff_file_kind(const std::string& path);

/// The report on one file (see exr_file_info, vdb_file_info; configs give {"path", "format":
/// "rivulet config", "hash", "yaml": the resolved config with defaults, as canonical YAML}). Throws
/// IoError naming the file when it is missing, not an image, volume or config, or damaged; a config
/// error keeps its ConfigError with file:line:column.
nlohmann::json file_info(const std::string& path);

/// A report as indented text for a terminal.
std::string format_file_info(const nlohmann::json& info);

}  // namespace rivulet::io
