// Reading the `droplets` level set (io/vdb_reader.h) and checking it. See droplets_vdb.h.
#include "rivulet/io/droplets_vdb.h"

#include <fmt/format.h>

#include "rivulet/core/error.h"
#include "rivulet/io/vdb_reader.h"

namespace rivulet::io {

openvdb::FloatGrid::Ptr read_droplets_grid(const std::string& path) {
  const openvdb::GridBase::Ptr base = read_vdb_grid(path, "droplets");
  auto grid = openvdb::gridPtrCast<openvdb::FloatGrid>(base);
  if (!grid) {
    throw IoError(fmt::format("VDB '{}': grid 'droplets' is a {}, expected a float level set", path,
                              base->valueType()));
  }
  if (grid->getGridClass() != openvdb::GRID_LEVEL_SET) {
    throw IoError(fmt::format("VDB '{}': grid 'droplets' is not a level set (class {})", path,
                              openvdb::GridBase::gridClassToString(grid->getGridClass())));
  }
  return grid;
}

}  // namespace rivulet::io
