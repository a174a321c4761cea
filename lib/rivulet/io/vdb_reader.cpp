// One grid of a .vdb file, parsed from memory by OpenVDB's archive reader. See vdb_reader.h.
#include "rivulet/io/vdb_reader.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <istream>
#include <limits>
#include <memory>
#include <streambuf>

#include <fmt/format.h>
#include <openvdb/Metadata.h>
#include <openvdb/io/Archive.h>
#include <openvdb/io/DelayedLoadMetadata.h>
#include <openvdb/io/GridDescriptor.h>
#include <openvdb/io/io.h>
#include <openvdb/math/Maps.h>

#include "rivulet/core/error.h"
#include "rivulet/core/message_text.h"
#include "rivulet/io/vdb_tree_check.h"

namespace rivulet::io {

namespace {

// The file's bytes as a seekable input stream buffer (OpenVDB seeks to each grid's offsets).
class MemoryBuffer : public std::streambuf {
 public:
  MemoryBuffer(char* data, std::size_t size) { setg(data, data, data + size); }

 protected:
  pos_type seekoff(off_type off, std::ios_base::seekdir dir, std::ios_base::openmode) override {
    char* from = dir == std::ios_base::beg ? eback() : dir == std::ios_base::cur ? gptr() : egptr();
    if (off < eback() - from || off > egptr() - from) return pos_type(off_type(-1));
    setg(eback(), from + off, egptr());
    return pos_type(gptr() - eback());
  }
  pos_type seekpos(pos_type pos, std::ios_base::openmode mode) override {
    return seekoff(off_type(pos), std::ios_base::beg, mode);
  }
};

IoError no_grid_error(const std::string& path, const std::string& name, const std::string& names) {
  return IoError(fmt::format("VDB '{}' has no grid '{}' (it has: {})", path, name,
                             names.empty() ? "none" : names));
}

// Refuses a header whose format version this OpenVDB cannot read before OpenVDB itself looks
// (it only logs a warning and reads on). `head` holds the file's first `n` bytes.
void check_format_version(const std::string& path, const unsigned char* head, std::size_t n) {
  if (n < 12) {
    throw IoError(fmt::format("'{}' is a damaged OpenVDB file: it ends inside its header", path));
  }
  const std::uint32_t version =
      head[8] | (head[9] << 8) | (head[10] << 16) | (static_cast<std::uint32_t>(head[11]) << 24);
  if (version < openvdb::OPENVDB_FILE_VERSION_NODE_MASK_COMPRESSION ||
      version > openvdb::OPENVDB_FILE_VERSION) {
    throw IoError(fmt::format(
        "'{}' is not a readable OpenVDB file: format version {} (this build reads {} to {})", path,
        version, static_cast<unsigned>(openvdb::OPENVDB_FILE_VERSION_NODE_MASK_COMPRESSION),
        openvdb::OPENVDB_FILE_VERSION));
  }
}

// OpenVDB's GridDescriptor::read takes the length of each name (unique name, grid type and, from
// the instancing format on, the instance parent) from the file and allocates it before reading;
// a damaged length asked for gigabytes, then put them into an exception's message. Each name must
// fit in what is left of the `size`-byte file.
void check_descriptor_names(std::istream& is, std::int64_t size, std::uint32_t file_version,
                            const std::string& path, std::int32_t index) {
  const std::streampos start = is.tellg();
  const int names = file_version >= openvdb::OPENVDB_FILE_VERSION_GRID_INSTANCING ? 3 : 2;
  for (int k = 0; k < names; ++k) {
    std::uint32_t length = 0;
    is.read(reinterpret_cast<char*>(&length), sizeof length);
    if (!is) break;  // GridDescriptor::read reports the end of the file
    const std::int64_t left = size - static_cast<std::int64_t>(is.tellg());
    if (static_cast<std::int64_t>(length) > left) {
      throw IoError(fmt::format(
          "VDB '{}' is damaged: grid {} has a name of {} bytes with {} bytes left in the file",
          path, index, length, left));
    }
    is.seekg(length, std::ios::cur);
  }
  is.clear();
  is.seekg(start);
}

// The value of a "__delayedload" metadata entry (io::DelayedLoadMetadata::readValue), `bytes`
// long, at the stream's position: a leaf count, then a mask byte per leaf and a compressed size
// per leaf (each block stored raw, or Blosc-compressed after its byte count; no sizes is a count
// of 2^32-1). OpenVDB sizes its arrays by the count and trusts the Blosc headers, so the count
// must be one the file can hold (a leaf takes at least its 64-byte mask) and each block must fit
// in the value with a header that matches it.
void check_delayed_load_value(std::istream& is, std::uint32_t bytes, std::int64_t file_size,
                              const std::string& path, std::uint32_t entry) {
  if (bytes == 0) return;
  std::string value(bytes, '\0');
  is.read(value.data(), bytes);
  std::size_t at = 0;
  const auto fail = [&](const std::string& what) {
    return IoError(fmt::format("VDB '{}' is damaged: metadata entry {} (delayed-load table) {}",
                               path, entry, what));
  };
  const auto u32 = [&]() {
    if (value.size() - at < 4) throw fail("ends early");
    std::uint32_t v = 0;
    std::memcpy(&v, value.data() + at, 4);
    at += 4;
    return v;
  };
  const std::uint32_t count = u32();
  if (static_cast<std::int64_t>(count) * 64 > file_size) {
    throw fail(fmt::format("counts {} leaves, more than the file can hold", count));
  }
  const auto array = [&](std::uint32_t stored, std::uint64_t element_bytes) {
    const std::uint64_t raw = count * element_bytes;
    if (stored == 0) {
      if (raw > value.size() - at) throw fail("has an array longer than its value");
      at += raw;
      return;
    }
    if (stored > value.size() - at || stored < 16) throw fail("has a block that does not fit");
    std::uint32_t nbytes = 0, cbytes = 0;  // Blosc's header: output and input sizes
    std::memcpy(&nbytes, value.data() + at + 4, 4);
    std::memcpy(&cbytes, value.data() + at + 12, 4);
    // compression::bloscCompress pads a short array (to 128 bytes), and the reader sizes its
    // buffer by the header.
    if (nbytes < raw || nbytes > std::max<std::uint64_t>(raw, 256) || cbytes != stored) {
      throw fail("has a Blosc block whose header does not match it");
    }
    at += stored;
  };
  array(u32(), 1);
  const std::uint32_t sizes = u32();
  if (sizes != std::numeric_limits<std::uint32_t>::max()) array(sizes, 8);
}

// The same for the file's and each grid's metadata (MetaMap::readMeta): a count, then per entry
// its name, its type name and its value, each after its length. OpenVDB reads each length
// without checking that the read succeeded (past the end of the file it uses whatever the
// variable held), copies an unknown type's value whole (a damaged length had it copy
// gigabytes), and reads a fixed-size type's value by the type's size whatever the length says.
// So all `count` entries must be in the file, every length must fit in what is left of it, and
// a fixed-size value must have its type's size.
void check_metadata_lengths(std::istream& is, std::int64_t size, const std::string& path) {
  const std::streampos start = is.tellg();
  std::uint32_t count = 0;
  is.read(reinterpret_cast<char*>(&count), sizeof count);
  if (!is) throw IoError(fmt::format("VDB '{}' is damaged: it ends inside its metadata", path));
  for (std::uint32_t entry = 0; entry < count; ++entry) {
    const auto length = [&](const char* field) {
      std::uint32_t bytes = 0;
      is.read(reinterpret_cast<char*>(&bytes), sizeof bytes);
      if (!is) {
        throw IoError(
            fmt::format("VDB '{}' is damaged: its metadata ends inside entry {} of {}, before {}",
                        path, entry, count, field));
      }
      const std::int64_t left = size - static_cast<std::int64_t>(is.tellg());
      if (static_cast<std::int64_t>(bytes) > left) {
        throw IoError(fmt::format(
            "VDB '{}' is damaged: metadata entry {} of {} has {} of {} bytes with {} bytes left "
            "in the file",
            path, entry, count, field, bytes, left));
      }
      return bytes;
    };
    is.seekg(length("a name"), std::ios::cur);
    std::string type(length("a type name"), '\0');
    is.read(type.data(), static_cast<std::streamsize>(type.size()));
    const std::uint32_t value_bytes = length("a value");
    if (type == openvdb::io::DelayedLoadMetadata::staticTypeName()) {
      check_delayed_load_value(is, value_bytes, size, path, entry);
      continue;
    }
    if (type != openvdb::StringMetadata::staticTypeName() &&
        openvdb::Metadata::isRegisteredType(type)) {
      const openvdb::Index32 type_bytes = openvdb::Metadata::createMetadata(type)->size();
      if (value_bytes != type_bytes) {
        throw IoError(fmt::format(
            "VDB '{}' is damaged: metadata entry {} of type {} has a value of {} bytes where "
            "the type holds {}",
            path, entry, type, value_bytes, type_bytes));
      }
    }
    is.seekg(value_bytes, std::ios::cur);
  }
  is.clear();
  is.seekg(start);
}

// Archive's readers are protected: this class is the one place that calls them.
class MemoryArchive : public openvdb::io::Archive {
 public:
  MemoryArchive(const char* data, std::int64_t size, const std::string& path)
      : data_(data), size_(size), path_(path) {}

  // The grid `name`, or null when openvdb::io::File must read it (an instance, or a file written
  // as a stream). With `check_all`, every grid's tree is checked (vdb_tree_check.h), else only
  // that of the grid asked for; an instance has every tree checked, as File reads them all.
  openvdb::GridBase::Ptr read(std::istream& is, const std::string& name, bool check_all) {
    readHeader(is);
    openvdb::io::StreamMetadata::Ptr stream_meta(new openvdb::io::StreamMetadata);
    openvdb::io::setStreamMetadataPtr(is, stream_meta, /*transfer=*/false);
    openvdb::io::setVersion(is, libraryVersion(), fileVersion());
    openvdb::io::setDataCompression(is, compression());
    openvdb::MetaMap file_meta;
    check_metadata_lengths(is, size_, path_);
    file_meta.readMeta(is);
    const std::int32_t count = readGridCount(is);
    if (!is || count < 0) {
      throw IoError(fmt::format("VDB '{}' is damaged: it ends inside its header", path_));
    }
    if (!inputHasGridOffsets()) return read_stream_layout(is, count, name);
    const std::streampos first = is.tellg();
    std::string names;
    for (std::int32_t i = 0; i < count; ++i) {
      const openvdb::io::GridDescriptor gd = descriptor(is, i);
      const std::string grid_name = gd.gridName();
      check_grid_metadata(is, gd.getGridPos());
      if (grid_name == name && gd.isInstance() && !check_all) {
        is.clear();
        is.seekg(first);
        for (std::int32_t k = 0; k < count; ++k) {
          const openvdb::io::GridDescriptor other = descriptor(is, k);
          if (!other.isInstance()) check_tree(is, other, other.getGridPos());
          is.seekg(other.getEndPos());
        }
        return nullptr;
      }
      if (!gd.isInstance() && (check_all || grid_name == name)) {
        check_tree(is, gd, gd.getGridPos());
      }
      if (grid_name == name) {
        if (gd.isInstance()) return nullptr;  // openvdb::io::File connects it to its tree
        return read_grid(is, gd, gd.getGridPos());
      }
      names += (names.empty() ? "" : ", ") + grid_name;
      is.seekg(gd.getEndPos());
    }
    throw no_grid_error(path_, name, names);
  }

 private:
  // Grid descriptor `index`, its names' lengths and offsets checked against the file.
  openvdb::io::GridDescriptor descriptor(std::istream& is, std::int32_t index) {
    openvdb::io::GridDescriptor gd;
    check_descriptor_names(is, size_, fileVersion(), path_, index);
    gd.read(is);
    if (!is)
      throw IoError(fmt::format("VDB '{}' is damaged: grid {} has no descriptor", path_, index));
    if (!inputHasGridOffsets()) return gd;
    const std::string grid_name = gd.gridName();
    if (gd.getEndPos() > size_) {
      throw IoError(
          fmt::format("VDB '{}' is truncated: grid '{}' ends at byte {} but the file has {} bytes",
                      path_, grid_name, gd.getEndPos(), size_));
    }
    // An instance has no data blocks of its own (block offset 0).
    const bool blocks_inside = gd.isInstance() || (gd.getGridPos() <= gd.getBlockPos() &&
                                                   gd.getBlockPos() <= gd.getEndPos());
    if (!(static_cast<std::int64_t>(is.tellg()) <= gd.getGridPos() &&
          gd.getGridPos() <= gd.getEndPos() && blocks_inside)) {
      throw IoError(fmt::format("VDB '{}' is damaged: grid '{}' has offsets {}, {}, {}", path_,
                                grid_name, gd.getGridPos(), gd.getBlockPos(), gd.getEndPos()));
    }
    return gd;
  }

  // A file written by openvdb::io::Stream: each grid's data follows its descriptor, and only
  // walking a tree finds where it ends. Every grid is checked.
  openvdb::GridBase::Ptr read_stream_layout(std::istream& is, std::int32_t count,
                                            const std::string& name) {
    openvdb::GridBase::Ptr found;
    for (std::int32_t i = 0; i < count; ++i) {
      const openvdb::io::GridDescriptor gd = descriptor(is, i);
      const std::int64_t start = is.tellg();
      check_grid_metadata(is, start);
      const std::int64_t end = check_tree(is, gd, start);
      if (!found && gd.gridName() == name && !gd.isInstance()) found = read_grid(is, gd, start);
      is.clear();
      is.seekg(end);
    }
    return found;  // null: openvdb::io::File reads it, or says the grid is not there
  }

  openvdb::GridBase::Ptr new_grid(const openvdb::io::GridDescriptor& gd) const {
    if (!openvdb::GridBase::isRegistered(gd.gridType())) {
      throw IoError(fmt::format("VDB '{}': grid '{}' has the unknown type {}", path_, gd.gridName(),
                                gd.gridType()));
    }
    openvdb::GridBase::Ptr grid = openvdb::GridBase::createGrid(gd.gridType());
    grid->setSaveFloatAsHalf(gd.saveFloatAsHalf());
    return grid;
  }

  openvdb::GridBase::Ptr read_grid(std::istream& is, const openvdb::io::GridDescriptor& gd,
                                   std::int64_t grid_pos) {
    openvdb::GridBase::Ptr grid = new_grid(gd);
    is.clear();
    is.seekg(grid_pos);
    Archive::readGrid(grid, gd, is);
    if (!is)
      throw IoError(fmt::format("VDB '{}' is damaged: grid '{}' is cut", path_, gd.gridName()));
    return grid;
  }

  // The grid's tree checked block by block before OpenVDB reads it: its compression flags,
  // metadata and transform are read as Archive::readGrid reads them, to find where it starts.
  // Returns the byte after the grid.
  std::int64_t check_tree(std::istream& is, const openvdb::io::GridDescriptor& gd,
                          std::int64_t grid_pos) {
    const std::streampos after = is.tellg();
    openvdb::GridBase::Ptr grid = new_grid(gd);
    is.clear();
    is.seekg(grid_pos);
    std::uint32_t grid_compression = 0;
    is.read(reinterpret_cast<char*>(&grid_compression), sizeof grid_compression);
    grid->readMeta(is);
    check_transform_name(is, gd);
    grid->readTransform(is);
    if (!is) {
      throw IoError(fmt::format("VDB '{}' is damaged: grid '{}' is cut", path_, gd.gridName()));
    }
    std::int64_t end = is.tellg();
    if (!gd.isInstance()) {
      const bool offsets = inputHasGridOffsets();
      const VdbTreeSpan span{end, offsets ? gd.getBlockPos() : -1, offsets ? gd.getEndPos() : -1};
      const VdbTreeFormat format{fileVersion(), grid_compression, gd.saveFloatAsHalf(),
                                 grid->baseTree().type()};
      if (grid->baseTree().type().find("_ptdataidx32_") != std::string::npos) point_grid_ = true;
      end = check_vdb_tree(data_, static_cast<std::size_t>(size_), span, format, path_,
                           gd.gridName());
    }
    is.clear();
    is.seekg(after);
    return end;
  }

  // math::Transform::read starts with its map's type name, allocated by the length before it,
  // and names an unknown one whole in its message.
  void check_transform_name(std::istream& is, const openvdb::io::GridDescriptor& gd) const {
    const std::streampos at = is.tellg();
    std::uint32_t length = 0;
    is.read(reinterpret_cast<char*>(&length), sizeof length);
    std::string map(std::min<std::uint32_t>(length, 256), '\0');
    is.read(map.data(), static_cast<std::streamsize>(map.size()));
    if (!is || length > 256 || !openvdb::math::MapRegistry::isRegistered(map)) {
      throw IoError(fmt::format("VDB '{}' is damaged: grid '{}' has no transform of a known kind",
                                path_, gd.gridName()));
    }
    is.seekg(at);
  }

  // A grid's own metadata, where Archive::readGrid reads it: after the grid's compression flags.
  void check_grid_metadata(std::istream& is, std::int64_t grid_pos) const {
    const std::streampos after = is.tellg();
    is.seekg(grid_pos);
    is.seekg(sizeof(std::uint32_t), std::ios::cur);
    check_metadata_lengths(is, size_, path_);
    is.clear();
    is.seekg(after);
  }

  const char* data_;
  std::int64_t size_;
  const std::string& path_;

 public:
  bool point_grid_ = false;  // a point grid's tree was checked (its buffers cannot be)
};

// A file written as a stream (openvdb::io::Stream) has no grid offsets to check, and an instanced
// grid needs the grid whose tree it shares: openvdb::io::File reads those.
openvdb::GridBase::Ptr read_sequential_file(const std::string& path, const std::string& name) {
  openvdb::io::File file(path);
  file.open(false);
  if (!file.hasGrid(name)) {
    std::string names;
    for (auto it = file.beginName(); it != file.endName(); ++it) {
      names += (names.empty() ? "" : ", ") + it.gridName();
    }
    throw no_grid_error(path, name, names);
  }
  return file.readGrid(name);
}

}  // namespace

void check_vdb_format_version(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError(fmt::format("cannot open VDB '{}'", path));
  std::array<unsigned char, 12> head{};
  in.read(reinterpret_cast<char*>(head.data()), head.size());
  check_format_version(path, head.data(), static_cast<std::size_t>(in.gcount()));
}

namespace {

// The grid `name` of `path`, every tree checked with `check_all`; null when `name` is empty and
// the file has been checked.
openvdb::GridBase::Ptr read_checked(const std::string& path, const std::string& name,
                                    bool check_all, bool* point_grid = nullptr) {
  openvdb::initialize();
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) throw IoError(fmt::format("cannot open VDB '{}'", path));
  const std::streamoff size = std::max<std::streamoff>(0, in.tellg());
  // Not value-initialised: every byte is read over.
  std::unique_ptr<char[]> bytes(new char[static_cast<std::size_t>(size) + 1]);
  in.seekg(0);
  in.read(bytes.get(), size);
  if (in.gcount() != size) throw IoError(fmt::format("cannot read VDB '{}'", path));
  in.close();
  check_format_version(path, reinterpret_cast<const unsigned char*>(bytes.get()),
                       static_cast<std::size_t>(size));
  MemoryBuffer buffer(bytes.get(), static_cast<std::size_t>(size));
  std::istream is(&buffer);
  try {
    MemoryArchive archive(bytes.get(), size, path);
    if (name.empty()) {
      try {
        archive.read(is, name, /*check_all=*/true);
      } catch (const IoError& e) {
        if (e.message().find("has no grid") == std::string::npos) throw;
      }
      if (point_grid) *point_grid = archive.point_grid_;
      return nullptr;
    }
    if (auto grid = archive.read(is, name, check_all)) return grid;
    bytes.reset();
    return read_sequential_file(path, name);
  } catch (const Error&) {
    throw;
  } catch (const std::bad_alloc&) {
    throw IoError(fmt::format("VDB '{}' is damaged: it asks for too much memory", path));
  } catch (const std::exception& e) {
    throw IoError(fmt::format("reading VDB '{}': {}", path, core::shortened(e.what())));
  }
}

}  // namespace

openvdb::GridBase::Ptr read_vdb_grid(const std::string& path, const std::string& name) {
  if (name.empty()) throw IoError(fmt::format("VDB '{}': no grid name asked for", path));
  return read_checked(path, name, /*check_all=*/false);
}

bool check_vdb_file(const std::string& path) {
  bool point_grid = false;
  read_checked(path, "", /*check_all=*/true, &point_grid);
  return point_grid;
}

}  // namespace rivulet::io
