// Reading the `droplets` level set with OpenVDB. See droplets_vdb.h.
#include "rivulet/comp/droplets_vdb.h"

#include <fmt/format.h>

#include "rivulet/core/error.h"

namespace rivulet::comp {

openvdb::FloatGrid::Ptr read_droplets_grid(const std::string& path) {
  openvdb::initialize();
  openvdb::GridBase::Ptr base;
  try {
    openvdb::io::File file(path);
    file.open(false);
    if (!file.hasGrid("droplets")) {
      std::string names;
      for (auto it = file.beginName(); it != file.endName(); ++it) {
        names += (names.empty() ? "" : ", ") + it.gridName();
      }
      throw IoError(fmt::format("VDB '{}' has no grid 'droplets' (it has: {})", path,
                                names.empty() ? "none" : names));
    }
    base = file.readGrid("droplets");
    file.close();
  } catch (const openvdb::Exception& e) {
    throw IoError(fmt::format("reading VDB '{}': {}", path, e.what()));
  }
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

}  // namespace rivulet::comp
