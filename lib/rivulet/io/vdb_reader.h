/// @file vdb_reader.h
/// @brief Reads one grid of a .vdb file: the file is read into memory in one go and parsed there
/// by OpenVDB's own archive reader (openvdb::io::Archive: header, file metadata, grid
/// descriptors, then Archive::readGrid, as openvdb::io::File does).
///
/// Why not openvdb::io::File: without delayed loading it reads through an std::ifstream that
/// seeks and reads for every leaf node, two system calls a leaf (0.6 s for the 62 k leaves of a
/// 10 k-drop frame here, against 0.1 s from memory); with delayed loading a truncated file fails
/// with a garbage message of up to gigabytes. Here every grid descriptor's end is checked
/// against the file's size before a grid is read, so a cut file is named as cut. A file written
/// as a stream (openvdb::io::Stream: no grid offsets), or a grid that is an instance of another
/// (sharing its tree), is left to openvdb::io::File. Before OpenVDB reads a tree, the size of
/// each of its blocks is checked against its node (vdb_tree_check.h): OpenVDB 10.0 reads a
/// damaged block past its buffer.
#pragma once

#include <string>

#include <openvdb/openvdb.h>

namespace rivulet::io {

/// Throws IoError naming `path` unless it starts with an OpenVDB header of a format version this
/// build reads: 222 (OpenVDB 2.0's, with node-mask compression) to this OpenVDB's own. OpenVDB
/// itself only logs a warning and reads on.
void check_vdb_format_version(const std::string& path);

/// The grid called `name` of the .vdb file `path` (the first, if several share the name).
/// Throws IoError naming the file when it cannot be opened, is not an OpenVDB file, is
/// truncated or damaged, or has no grid `name` (the message lists the grids it has).
openvdb::GridBase::Ptr read_vdb_grid(const std::string& path, const std::string& name);

/// Checks the whole file as read_vdb_grid checks one grid: its layout and every grid's tree.
/// Throws IoError naming what is wrong; returns when openvdb::io::File may read it, true when
/// the file has a point grid (whose attribute buffers are not checked).
bool check_vdb_file(const std::string& path);

}  // namespace rivulet::io
