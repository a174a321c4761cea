// VDB report for `rivulet info`: openvdb::io::File reads the grids, OpenVDB's own tree queries
// count active voxels and bound them.
#include "rivulet/io/vdb_info.h"

#include <openvdb/openvdb.h>
#include <openvdb/points/PointCount.h>
#include <openvdb/points/PointDataGrid.h>

#include <algorithm>
#include <filesystem>

#include <fmt/format.h>

#include "rivulet/core/error.h"
#include "rivulet/core/message_text.h"
#include "rivulet/io/isolated_read.h"
#include "rivulet/io/vdb_reader.h"

namespace rivulet::io {

namespace {

using nlohmann::json;

template <class T>
bool typed_value(const openvdb::Metadata& m, json& out) {
  const auto* typed = dynamic_cast<const openvdb::TypedMetadata<T>*>(&m);
  if (!typed) return false;
  out = typed->value();
  return true;
}

template <class VecT>
bool vector_value(const openvdb::Metadata& m, json& out) {
  const auto* typed = dynamic_cast<const openvdb::TypedMetadata<VecT>*>(&m);
  if (!typed) return false;
  out = json::array();
  for (int i = 0; i < VecT::size; ++i) out.push_back(typed->value()[i]);
  return true;
}

json metadata_value(const openvdb::Metadata& m) {
  json v;
  if (typed_value<std::string>(m, v) || typed_value<bool>(m, v) || typed_value<float>(m, v) ||
      typed_value<double>(m, v) || typed_value<openvdb::Int32>(m, v) ||
      typed_value<openvdb::Int64>(m, v) || vector_value<openvdb::Vec2i>(m, v) ||
      vector_value<openvdb::Vec2s>(m, v) || vector_value<openvdb::Vec2d>(m, v) ||
      vector_value<openvdb::Vec3i>(m, v) || vector_value<openvdb::Vec3s>(m, v) ||
      vector_value<openvdb::Vec3d>(m, v)) {
    return v;
  }
  return m.str();
}

json metadata_json(const openvdb::MetaMap& meta) {
  json out = json::object();
  for (auto it = meta.beginMeta(); it != meta.endMeta(); ++it) {
    if (it->second) out[it->first] = metadata_value(*it->second);
  }
  return out;
}

json vec3_json(const openvdb::Vec3d& v) {
  return {v.x(), v.y(), v.z()};
}
json coord_json(const openvdb::Coord& c) {
  return {c.x(), c.y(), c.z()};
}

json grid_json(const openvdb::GridBase& grid) {
  json g{{"name", grid.getName()},
         {"valueType", grid.valueType()},
         {"class", openvdb::GridBase::gridClassToString(grid.getGridClass())},
         {"voxelSize", vec3_json(grid.voxelSize())},
         {"activeVoxels", grid.activeVoxelCount()},
         {"worldSpaceVector", grid.isInWorldSpace()}};
  const openvdb::CoordBBox box = grid.evalActiveVoxelBoundingBox();
  if (box.empty()) {
    g["indexBBox"] = nullptr;
    g["worldBBox"] = nullptr;
  } else {
    g["indexBBox"] = {{"min", coord_json(box.min())}, {"max", coord_json(box.max())}};
    // World extent of the active voxels' cells (voxel centres +- half a voxel).
    const openvdb::BBoxd cells(box.min().asVec3d() - 0.5, box.max().asVec3d() + 0.5);
    const openvdb::BBoxd world = grid.transform().indexToWorld(cells);
    g["worldBBox"] = {{"min", vec3_json(world.min())}, {"max", vec3_json(world.max())}};
  }
  if (const auto* points = dynamic_cast<const openvdb::points::PointDataGrid*>(&grid)) {
    g["points"] = openvdb::points::pointCount(points->tree());
    json attributes = json::array();
    const auto leaf = points->tree().cbeginLeaf();
    if (leaf) {
      const auto& descriptor = leaf->attributeSet().descriptor();
      for (const auto& [name, index] : descriptor.map()) {
        attributes.push_back({{"name", name}, {"type", descriptor.valueType(index)}});
      }
    }
    g["attributes"] = std::move(attributes);
  }
  g["metadata"] = metadata_json(grid);
  return g;
}

}  // namespace

namespace {

// The report, read by openvdb::io::File (after check_vdb_file).
json read_info(const std::string& path) {
  try {
    openvdb::io::File file(path);
    file.open(/*delayLoad=*/false);
    json info{{"path", path},
              {"format", "OpenVDB"},
              {"libraryVersion", file.version()},
              {"metadata", metadata_json(*file.getMetadata())},
              {"grids", json::array()}};
    const openvdb::GridPtrVecPtr grids = file.getGrids();
    for (const auto& grid : *grids) {
      if (grid) info["grids"].push_back(grid_json(*grid));
    }
    file.close();
    return info;
  } catch (const Error&) {
    throw;
  } catch (const std::bad_alloc&) {
    throw IoError(fmt::format("'{}' is a damaged OpenVDB file: it asks for too much memory", path));
  } catch (const std::exception& e) {
    throw IoError(
        fmt::format("'{}' is not a readable OpenVDB file: {}", path, core::shortened(e.what())));
  }
}

}  // namespace

nlohmann::json vdb_file_info(const std::string& path, std::size_t point_memory_bytes) {
  openvdb::initialize();
  check_vdb_format_version(path);
  // The comp's reader first: it checks the layout (names and grid offsets against the file's
  // size) and every tree's blocks before anything is allocated from the file's numbers.
  if (!check_vdb_file(path)) return read_info(path);
  // A point grid's attribute buffers are not checked before OpenVDB reads them: the read runs
  // in a child, with memory for a file several hundred times the size (a point grid's buffers
  // are compressed at most that much).
  const std::size_t limit =
      point_memory_bytes > 0
          ? point_memory_bytes
          : std::max<std::size_t>(std::size_t{2} << 30, 256 * std::filesystem::file_size(path));
  return json::parse(read_isolated(path, limit, [&] { return read_info(path).dump(); }));
}

}  // namespace rivulet::io
