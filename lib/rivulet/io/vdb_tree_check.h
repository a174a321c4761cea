/// @file vdb_tree_check.h
/// @brief Checks the size of every block of a grid's tree in a .vdb file before OpenVDB reads it.
///
/// OpenVDB 10.0 reads a compressed block by first reading its byte count from the file, and for
/// an uncompressed block (a count <= 0) reads that many bytes into a buffer sized for the node
/// before comparing the two (io::bloscFromStream, io::unzipFromStream): a damaged count writes
/// past the buffer. This walk follows the stream layout OpenVDB's readers use for the standard
/// tree (RootNode, two InternalNode levels of 32^3 and 16^3, LeafNode of 8^3:
/// RootNode::readTopology, InternalNode::readTopology, LeafNode::readTopology/readBuffers and
/// io::readCompressedValues) and checks that each block holds exactly the bytes its node asks
/// for, that the topology ends where the grid descriptor says the data blocks begin, and that the
/// data blocks end where the grid ends. Point grids' leaf buffers (attribute sets, written in
/// several passes) are not walked: only their topology is checked.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

namespace rivulet::io {

/// What a grid's tree is stored with: from the file header, the grid descriptor and the grid.
struct VdbTreeFormat {
  std::uint32_t file_version = 0;  ///< at least OPENVDB_FILE_VERSION_NODE_MASK_COMPRESSION
  std::uint32_t compression = 0;   ///< the grid's io::COMPRESS_* flags
  bool half_float = false;         ///< saved with floating-point values as half
  std::string tree_type;           ///< TreeBase::type(): "Tree_float_5_4_3", "Tree_mask_5_4_3"...
};

/// Where the tree lies in the file's bytes `data` (of `size` bytes): its topology from
/// `topology_pos` to `block_pos`, its data blocks from `block_pos` to `end_pos`. In a file
/// written as a stream (no grid offsets) `block_pos` and `end_pos` are -1: the data blocks follow
/// the topology, and the walk finds where they end.
struct VdbTreeSpan {
  std::int64_t topology_pos = 0;
  std::int64_t block_pos = 0;
  std::int64_t end_pos = 0;
};

/// Throws IoError naming `path`, `grid` and the block when a block's size does not fit its node
/// or the file, when the tree is not one of OpenVDB's standard grids (their value types, in the
/// 5-4-3 configuration), or when
/// the tree does not end where the grid descriptor says. Returns the byte after the tree.
std::int64_t check_vdb_tree(const char* data, std::size_t size, const VdbTreeSpan& span,
                            const VdbTreeFormat& format, const std::string& path,
                            const std::string& grid);

}  // namespace rivulet::io
