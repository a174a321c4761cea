// The block sizes of a grid's tree checked against its nodes, in OpenVDB 10's stream layout. See
// vdb_tree_check.h.
#include "rivulet/io/vdb_tree_check.h"

#include <bitset>
#include <cstring>
#include <vector>

#include <fmt/format.h>
#include <openvdb/io/Compression.h>
#include <openvdb/version.h>

#include "rivulet/core/error.h"

namespace rivulet::io {

namespace {

// How a value type's values are stored: bytes a value, bytes a value saved as half (0: not a
// floating-point type) and what its leaves hold.
enum class LeafKind { kValues, kBool, kMask, kPoints };
struct ValueLayout {
  std::int64_t bytes = 0;
  std::int64_t half_bytes = 0;
  LeafKind leaf = LeafKind::kValues;
};

// The value types of the grids openvdb::initialize() registers (openvdb/openvdb.h's GridTypes).
bool value_layout(const std::string& type, ValueLayout& out) {
  struct Entry {
    const char* name;
    ValueLayout layout;
  };
  static const Entry kTypes[] = {
      {"float", {4, 2, LeafKind::kValues}},   {"double", {8, 2, LeafKind::kValues}},
      {"int32", {4, 0, LeafKind::kValues}},   {"int64", {8, 0, LeafKind::kValues}},
      {"vec3i", {12, 0, LeafKind::kValues}},  {"vec3s", {12, 6, LeafKind::kValues}},
      {"vec3d", {24, 6, LeafKind::kValues}},  {"bool", {1, 0, LeafKind::kBool}},
      {"mask", {1, 0, LeafKind::kMask}},      {"ptdataidx32", {4, 0, LeafKind::kPoints}},
      {"ptidx32", {4, 0, LeafKind::kPoints}},
  };
  for (const Entry& e : kTypes) {
    if (type == e.name) {
      out = e.layout;
      return true;
    }
  }
  return false;
}

constexpr std::int64_t kLeafMaskBytes = 512 / 8;  // an 8^3 leaf's value mask
constexpr std::int64_t kOriginBytes = 3 * 4;      // a node's origin: three Int32
constexpr std::int64_t kBloscHeaderBytes = 16;    // BLOSC_MIN_HEADER_LENGTH
constexpr unsigned kBloscMemcpyed = 0x2;          // BLOSC_MEMCPYED in the header's flags

std::int64_t count_on(const char* mask, std::int64_t bytes) {
  std::int64_t on = 0;
  for (std::int64_t i = 0; i < bytes; i += 8) {
    std::uint64_t word = 0;
    std::memcpy(&word, mask + i, sizeof word);
    on += static_cast<std::int64_t>(std::bitset<64>(word).count());
  }
  return on;
}

std::uint32_t u32_at(const char* p) {
  std::uint32_t v = 0;
  std::memcpy(&v, p, sizeof v);
  return v;
}

class TreeWalk {
 public:
  TreeWalk(const char* data, std::size_t size, const VdbTreeFormat& format,
           const ValueLayout& layout, const std::string& path, const std::string& grid)
      : data_(data),
        size_(static_cast<std::int64_t>(size)),
        format_(format),
        layout_(layout),
        path_(path),
        grid_(grid) {}

  // Tree::readTopology (a buffer count), then RootNode::readTopology: background, tile and
  // child counts, tiles, then each child.
  std::int64_t topology(std::int64_t from, std::int64_t to) {
    start(from, to);
    take(4, "a buffer count");
    take(layout_.bytes, "a background value");
    const std::uint32_t tiles = get<std::uint32_t>("a tile count");
    const std::uint32_t children = get<std::uint32_t>("a child count");
    if (tiles == 0 && children == 0) return pos_;
    take(static_cast<std::int64_t>(tiles) * (kOriginBytes + layout_.bytes + 1), "its root tiles");
    std::int32_t previous[3] = {0, 0, 0};
    for (std::uint32_t n = 0; n < children; ++n) {
      std::int32_t origin[3];
      std::memcpy(origin, take(kOriginBytes, "a root child's origin"), sizeof origin);
      // The root's table is a std::map ordered by Coord: its buffers are read in that order,
      // which is the order a writer writes its children.
      if (n > 0 && !std::lexicographical_compare(previous, previous + 3, origin, origin + 3)) {
        fail(fmt::format("has root children out of order ({}, {}, {} after {}, {}, {})", origin[0],
                         origin[1], origin[2], previous[0], previous[1], previous[2]));
      }
      std::memcpy(previous, origin, sizeof origin);
      internal(/*log2_dim=*/5);
    }
    return pos_;
  }

  // Tree::readBuffers: each leaf's buffer, in the order the topology gave the leaves.
  std::int64_t buffers(std::int64_t from, std::int64_t to) {
    start(from, to);
    if (layout_.leaf == LeafKind::kPoints) {
      if (to < 0)
        fail("is a point grid in a file without grid offsets, which rivulet does not read");
      return to;
    }
    for (const char* topology_mask : leaf_masks_) {
      const char* mask = take(kLeafMaskBytes, "a leaf's value mask");
      switch (layout_.leaf) {
        case LeafKind::kValues:
          // A seekable stream (openvdb::io::File) keeps the topology's mask, a memory stream
          // reads this copy: they must be the same for both to read the same bytes.
          if (std::memcmp(mask, topology_mask, kLeafMaskBytes) != 0) {
            fail("has a leaf whose value mask differs between its topology and its data");
          }
          compressed_values(512, count_on(mask, kLeafMaskBytes), kLeafMaskBytes);
          break;
        case LeafKind::kBool:
          take(kOriginBytes + kLeafMaskBytes, "a leaf's origin and values");
          break;
        case LeafKind::kMask:
        case LeafKind::kPoints:
          take(kOriginBytes, "a leaf's origin");
          break;
      }
    }
    return pos_;
  }

  void expect_end(std::int64_t at, std::int64_t expected, const char* part) const {
    if (expected >= 0 && at != expected) {
      fail(fmt::format("has its {} ending at byte {} where its descriptor says {}", part, at,
                       expected));
    }
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw IoError(
        fmt::format("VDB '{}' is damaged: grid '{}' {} (byte {})", path_, grid_, what, pos_));
  }

  void start(std::int64_t from, std::int64_t to) {
    if (from < 0 || from > size_) fail("starts outside the file");
    pos_ = from;
    limit_ = to < 0 ? size_ : std::min(to, size_);
  }

  const char* take(std::int64_t bytes, const char* what) {
    if (bytes < 0 || bytes > limit_ - pos_) {
      fail(fmt::format("has {} of {} bytes with {} left", what, bytes, limit_ - pos_));
    }
    const char* p = data_ + pos_;
    pos_ += bytes;
    return p;
  }

  template <class T>
  T get(const char* what) {
    T v{};
    std::memcpy(&v, take(sizeof v, what), sizeof v);
    return v;
  }

  // InternalNode::readTopology: child mask, value mask, the node's values, then its children.
  void internal(int log2_dim) {
    const std::int64_t values = std::int64_t{1} << (3 * log2_dim);
    const std::int64_t mask_bytes = values / 8;
    const char* child_mask = take(mask_bytes, "an internal node's child mask");
    const char* value_mask = take(mask_bytes, "an internal node's value mask");
    compressed_values(values, count_on(value_mask, mask_bytes), mask_bytes);
    const std::int64_t children = count_on(child_mask, mask_bytes);
    for (std::int64_t n = 0; n < children; ++n) {
      if (log2_dim == 5) {
        internal(4);
      } else {
        leaf_masks_.push_back(take(kLeafMaskBytes, "a leaf's value mask"));
      }
    }
  }

  // io::readCompressedValues: a flag byte, inactive values, a selection mask, then the values
  // (only the active ones under active-mask compression) in one block.
  void compressed_values(std::int64_t count, std::int64_t active, std::int64_t mask_bytes) {
    const auto flag = get<std::uint8_t>("a value-compression flag");
    using namespace openvdb::io;
    if (flag > NO_MASK_AND_ALL_VALS)
      fail(fmt::format("has an unknown value-compression flag {}", flag));
    if (flag == NO_MASK_AND_ONE_INACTIVE_VAL || flag == MASK_AND_ONE_INACTIVE_VAL ||
        flag == MASK_AND_TWO_INACTIVE_VALS) {
      take(layout_.bytes * (flag == MASK_AND_TWO_INACTIVE_VALS ? 2 : 1), "inactive values");
    }
    if (flag == MASK_AND_NO_INACTIVE_VALS || flag == MASK_AND_ONE_INACTIVE_VAL ||
        flag == MASK_AND_TWO_INACTIVE_VALS) {
      take(mask_bytes, "a selection mask");
    }
    if ((format_.compression & COMPRESS_ACTIVE_MASK) && flag != NO_MASK_AND_ALL_VALS) {
      count = active;
    }
    const bool half = format_.half_float && layout_.half_bytes > 0;
    if (half && count == 0) return;  // io::HalfReader reads nothing for no values
    block(count * (half ? layout_.half_bytes : layout_.bytes));
  }

  // io::readData: one block of `bytes` bytes, compressed (io::bloscFromStream,
  // io::unzipFromStream: a byte count first, <= 0 for a block stored uncompressed) or not.
  void block(std::int64_t bytes) {
    using namespace openvdb::io;
    if (!(format_.compression & (COMPRESS_BLOSC | COMPRESS_ZIP))) {
      take(bytes, "a block of values");
      return;
    }
    const auto stored = get<std::int64_t>("a block's byte count");
    if (stored <= 0) {
      if (stored != -bytes) {
        fail(fmt::format("has an uncompressed block of byte count {} where its node holds {}",
                         stored, bytes));
      }
      take(bytes, "a block of values");
      return;
    }
    const char* compressed = take(stored, "a compressed block");
    if (!(format_.compression & COMPRESS_BLOSC)) return;  // zlib never writes past its output
    // Blosc's decoder trusts its header's sizes: they must be this block's.
    if (stored < kBloscHeaderBytes || u32_at(compressed + 4) != static_cast<std::uint64_t>(bytes) ||
        u32_at(compressed + 12) != static_cast<std::uint64_t>(stored) ||
        ((static_cast<unsigned char>(compressed[2]) & kBloscMemcpyed) &&
         stored != bytes + kBloscHeaderBytes)) {
      fail(fmt::format("has a Blosc block whose header does not match its {} bytes for {}", stored,
                       bytes));
    }
  }

  const char* data_;
  std::int64_t size_;
  const VdbTreeFormat& format_;
  ValueLayout layout_;
  const std::string& path_;
  const std::string& grid_;
  std::int64_t pos_ = 0;
  std::int64_t limit_ = 0;
  std::vector<const char*> leaf_masks_;  // each leaf's topology mask, in reading order
};

}  // namespace

std::int64_t check_vdb_tree(const char* data, std::size_t size, const VdbTreeSpan& span,
                            const VdbTreeFormat& format, const std::string& path,
                            const std::string& grid) {
  if (format.file_version < openvdb::OPENVDB_FILE_VERSION_NODE_MASK_COMPRESSION) {
    throw IoError(
        fmt::format("VDB '{}': grid '{}' is in format version {}, older than the {} "
                    "rivulet reads trees of",
                    path, grid, format.file_version,
                    static_cast<unsigned>(openvdb::OPENVDB_FILE_VERSION_NODE_MASK_COMPRESSION)));
  }
  // A standard tree's type name is Tree_<value type>_5_4_3.
  const std::string prefix = "Tree_", suffix = "_5_4_3";
  const std::string& type = format.tree_type;
  ValueLayout layout;
  if (type.size() <= prefix.size() + suffix.size() || type.compare(0, prefix.size(), prefix) != 0 ||
      type.compare(type.size() - suffix.size(), suffix.size(), suffix) != 0 ||
      !value_layout(type.substr(prefix.size(), type.size() - prefix.size() - suffix.size()),
                    layout)) {
    throw IoError(
        fmt::format("VDB '{}': grid '{}' has a tree of type '{}', which rivulet does "
                    "not read",
                    path, grid, type));
  }
  TreeWalk walk(data, size, format, layout, path, grid);
  const std::int64_t topology_end = walk.topology(span.topology_pos, span.block_pos);
  walk.expect_end(topology_end, span.block_pos, "topology");
  const std::int64_t end =
      walk.buffers(span.block_pos < 0 ? topology_end : span.block_pos, span.end_pos);
  walk.expect_end(end, span.end_pos, "data");
  return end;
}

}  // namespace rivulet::io
