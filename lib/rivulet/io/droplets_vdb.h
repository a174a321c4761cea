/// @file droplets_vdb.h
/// @brief Reads the `droplets` level set of one frame's VDB (DESIGN.md "Per-frame outputs") for
/// `--mode raytrace`, with errors that name the file and what is wrong.
#pragma once

#include <string>

#include <openvdb/openvdb.h>

namespace rivulet::io {

/// The FloatGrid `droplets` of `path`. Throws IoError naming the file when it cannot be read,
/// has no `droplets` grid, or that grid is not a float level set.
openvdb::FloatGrid::Ptr read_droplets_grid(const std::string& path);

}  // namespace rivulet::io
