// One grid of a .vdb file, parsed from memory by OpenVDB's archive reader. See vdb_reader.h.
#include "rivulet/io/vdb_reader.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <fstream>
#include <istream>
#include <memory>
#include <streambuf>

#include <fmt/format.h>
#include <openvdb/io/Archive.h>
#include <openvdb/io/GridDescriptor.h>
#include <openvdb/io/io.h>

#include "rivulet/core/error.h"
#include "rivulet/core/message_text.h"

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
  if (version < openvdb::OPENVDB_FILE_VERSION_ROOTNODE_MAP ||
      version > openvdb::OPENVDB_FILE_VERSION) {
    throw IoError(fmt::format(
        "'{}' is not a readable OpenVDB file: format version {} (this build reads {} to {})", path,
        version, static_cast<unsigned>(openvdb::OPENVDB_FILE_VERSION_ROOTNODE_MAP),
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

// The same for the file's metadata (MetaMap::readMeta): a count, then per entry its name, its type
// name and its value, each after its length; a damaged length of an unknown type's value had
// OpenVDB copy gigabytes. Every length must fit in what is left of the file.
void check_metadata_lengths(std::istream& is, std::int64_t size, const std::string& path) {
  const std::streampos start = is.tellg();
  std::int32_t count = 0;
  is.read(reinterpret_cast<char*>(&count), sizeof count);
  for (std::int32_t entry = 0; is && entry < count; ++entry) {
    for (int field = 0; field < 3; ++field) {
      std::uint32_t length = 0;
      is.read(reinterpret_cast<char*>(&length), sizeof length);
      if (!is) break;  // MetaMap::readMeta reports the end of the file
      const std::int64_t left = size - static_cast<std::int64_t>(is.tellg());
      if (static_cast<std::int64_t>(length) > left) {
        throw IoError(fmt::format(
            "VDB '{}' is damaged: metadata entry {} has a field of {} bytes with {} bytes left "
            "in the file",
            path, entry, length, left));
      }
      is.seekg(length, std::ios::cur);
    }
  }
  is.clear();
  is.seekg(start);
}

// Archive's readers are protected: this class is the one place that calls them.
class MemoryArchive : public openvdb::io::Archive {
 public:
  openvdb::GridBase::Ptr read(std::istream& is, std::int64_t size, const std::string& path,
                              const std::string& name) {
    readHeader(is);
    openvdb::io::StreamMetadata::Ptr stream_meta(new openvdb::io::StreamMetadata);
    openvdb::io::setStreamMetadataPtr(is, stream_meta, /*transfer=*/false);
    openvdb::io::setVersion(is, libraryVersion(), fileVersion());
    openvdb::io::setDataCompression(is, compression());
    openvdb::MetaMap file_meta;
    check_metadata_lengths(is, size, path);
    file_meta.readMeta(is);
    if (!inputHasGridOffsets()) return nullptr;  // a stream: see read_sequential_file
    const std::int32_t count = readGridCount(is);
    if (!is || count < 0) {
      throw IoError(fmt::format("VDB '{}' is damaged: it ends inside its header", path));
    }
    std::string names;
    for (std::int32_t i = 0; i < count; ++i) {
      openvdb::io::GridDescriptor gd;
      check_descriptor_names(is, size, fileVersion(), path, i);
      gd.read(is);
      if (!is)
        throw IoError(fmt::format("VDB '{}' is damaged: grid {} has no descriptor", path, i));
      const std::string grid_name = gd.gridName();
      if (gd.getEndPos() > size) {
        throw IoError(fmt::format(
            "VDB '{}' is truncated: grid '{}' ends at byte {} but the file has {} bytes", path,
            grid_name, gd.getEndPos(), size));
      }
      // An instance has no data blocks of its own (block offset 0).
      const bool blocks_inside = gd.isInstance() || (gd.getGridPos() <= gd.getBlockPos() &&
                                                     gd.getBlockPos() <= gd.getEndPos());
      if (!(static_cast<std::int64_t>(is.tellg()) <= gd.getGridPos() &&
            gd.getGridPos() <= gd.getEndPos() && blocks_inside)) {
        throw IoError(fmt::format("VDB '{}' is damaged: grid '{}' has offsets {}, {}, {}", path,
                                  grid_name, gd.getGridPos(), gd.getBlockPos(), gd.getEndPos()));
      }
      check_grid_metadata(is, gd, size, path);
      // An instance shares another grid's tree: openvdb::io::File connects the two.
      if (grid_name == name && gd.isInstance()) return nullptr;
      if (grid_name == name) {
        if (!openvdb::GridBase::isRegistered(gd.gridType())) {
          throw IoError(fmt::format("VDB '{}': grid '{}' has the unknown type {}", path, name,
                                    gd.gridType()));
        }
        openvdb::GridBase::Ptr grid = openvdb::GridBase::createGrid(gd.gridType());
        grid->setSaveFloatAsHalf(gd.saveFloatAsHalf());
        is.seekg(gd.getGridPos());
        Archive::readGrid(grid, gd, is);
        if (!is) throw IoError(fmt::format("VDB '{}' is damaged: grid '{}' is cut", path, name));
        return grid;
      }
      names += (names.empty() ? "" : ", ") + grid_name;
      is.seekg(gd.getEndPos());
    }
    throw no_grid_error(path, name, names);
  }

 private:
  // A grid's own metadata, where Archive::readGrid reads it: after the grid's compression flags.
  void check_grid_metadata(std::istream& is, const openvdb::io::GridDescriptor& gd,
                           std::int64_t size, const std::string& path) const {
    const std::streampos after = is.tellg();
    is.seekg(gd.getGridPos());
    if (fileVersion() >= openvdb::OPENVDB_FILE_VERSION_NODE_MASK_COMPRESSION) {
      is.seekg(sizeof(std::uint32_t), std::ios::cur);
    }
    check_metadata_lengths(is, size, path);
    is.clear();
    is.seekg(after);
  }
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

openvdb::GridBase::Ptr read_vdb_grid(const std::string& path, const std::string& name) {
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
    if (auto grid = MemoryArchive().read(is, size, path, name)) return grid;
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

}  // namespace rivulet::io
