/// @file vdb_info.h
/// @brief What `rivulet info` says about an OpenVDB file: its file metadata and, per grid, name,
/// value type, class, voxel size, active voxel count, index and world bounding boxes and
/// metadata (point grids also give their point count and attributes). Read with openvdb::io.
#pragma once

#include <cstddef>
#include <string>

#include <nlohmann/json.hpp>

namespace rivulet::io {

/// The VDB at `path` as JSON: {"path", "format": "OpenVDB", "libraryVersion", "metadata": {...},
/// "grids": [{"name", "valueType", "class", "voxelSize": [x,y,z], "activeVoxels",
/// "indexBBox": {"min", "max"}, "worldBBox": {"min", "max"}, "metadata": {...},
/// "points" (point grids only), "attributes" (point grids only)}]}.
/// Throws IoError naming `path` when it is missing, not a VDB, or damaged. A file with a point
/// grid is read in a child process (isolated_read.h) whose heap may grow by `point_memory_bytes`
/// (0: max(2 GB, 256 times the file)).
nlohmann::json vdb_file_info(const std::string& path, std::size_t point_memory_bytes = 0);

}  // namespace rivulet::io
