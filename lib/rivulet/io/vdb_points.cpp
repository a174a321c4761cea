// Drops as OpenVDB points (openvdb::points: createPointDataGrid, appendAttribute,
// populateAttribute), the layout Houdini's VDB points read (with `pscale` for Houdini names).
#include "rivulet/io/vdb_points.h"

#include <openvdb/points/PointAttribute.h>
#include <openvdb/points/PointConversion.h>
#include <openvdb/tools/PointIndexGrid.h>

#include <cmath>
#include <cstdint>

namespace rivulet::io {

openvdb::points::PointDataGrid::Ptr build_drop_points(const std::vector<sim::Droplet>& drops,
                                                      sim::DropsSide face, double glass_thickness_m,
                                                      const std::vector<double>* pscale_m) {
  namespace pts = openvdb::points;
  openvdb::initialize();
  const double z_face = face == sim::DropsSide::Near ? 0.0 : -glass_thickness_m;
  std::vector<openvdb::Vec3R> positions;
  std::vector<openvdb::Vec3f> velocities;
  std::vector<float> volumes;
  std::vector<std::int64_t> ids;
  std::vector<float> pscales;
  for (std::size_t i = 0; i < drops.size(); ++i) {
    const sim::Droplet& d = drops[i];
    if (!(d.volume_m3 > 0) || !std::isfinite(d.x_m) || !std::isfinite(d.y_m)) continue;
    if (pscale_m) pscales.push_back(static_cast<float>(pscale_m->at(i)));
    positions.emplace_back(d.x_m, d.y_m, z_face);
    velocities.emplace_back(static_cast<float>(d.vx_m_s), static_cast<float>(d.vy_m_s), 0.f);
    volumes.push_back(static_cast<float>(d.volume_m3));
    ids.push_back(static_cast<std::int64_t>(d.id));
  }
  const pts::PointAttributeVector<openvdb::Vec3R> position_wrapper(positions);
  const float voxel = pts::computeVoxelSize(position_wrapper, 8);
  const auto transform = openvdb::math::Transform::createLinearTransform(voxel);
  const auto index = openvdb::tools::createPointIndexGrid<openvdb::tools::PointIndexGrid>(
      position_wrapper, *transform);
  auto grid = pts::createPointDataGrid<pts::NullCodec, pts::PointDataGrid>(*index, position_wrapper,
                                                                           *transform);
  auto& tree = grid->tree();
  pts::appendAttribute<openvdb::Vec3f>(tree, "v");
  pts::populateAttribute(tree, index->tree(), "v",
                         pts::PointAttributeVector<openvdb::Vec3f>(velocities));
  pts::appendAttribute<float>(tree, "volume");
  pts::populateAttribute(tree, index->tree(), "volume", pts::PointAttributeVector<float>(volumes));
  pts::appendAttribute<std::int64_t>(tree, "id");
  pts::populateAttribute(tree, index->tree(), "id", pts::PointAttributeVector<std::int64_t>(ids));
  if (pscale_m) {
    pts::appendAttribute<float>(tree, "pscale");
    pts::populateAttribute(tree, index->tree(), "pscale",
                           pts::PointAttributeVector<float>(pscales));
  }
  grid->setName("drops");
  return grid;
}

}  // namespace rivulet::io
