/// @file vdb_points.h
/// @brief The drops of one frame as OpenVDB points (`PointDataGrid` "drops", openvdb::points) for
/// Houdini: P at the centre of each drop's contact disc on the glass face that `face` names
/// (world space, metres), v its velocity (m/s), volume (m^3) and id (the drop's stable id).
#pragma once

#include <vector>

#include <openvdb/points/PointDataGrid.h>

#include "rivulet/field/aov_frame.h"
#include "rivulet/sim/droplet.h"

namespace rivulet::io {

/// Points for the drops with a positive volume and a finite position. The grid's voxel size is
/// picked by openvdb::points::computeVoxelSize (about 8 points a voxel). With `pscale_m` (one
/// value per drop, in the order of `drops`), also a float `pscale` attribute (Houdini's point
/// size: the contact radius in metres).
openvdb::points::PointDataGrid::Ptr build_drop_points(
    const std::vector<sim::Droplet>& drops, sim::DropsSide face, double glass_thickness_m,
    const std::vector<double>* pscale_m = nullptr);

}  // namespace rivulet::io
