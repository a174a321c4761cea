/// @file vdb_level_set.h
/// @brief The `droplets` level set (and optional `velocity` grid) of one frame, built from the
/// water height field of field/height_field.h, so the VDB agrees with the AOVs: where the field
/// joins two close drops with a bridge, the level set is one joined shape.
///
/// Geometry (DESIGN.md "Units and coordinates"): with z' the distance from the glass face that
/// `face` names (near: z' = z; far: z' = -glass_thickness - z), a point is water when
/// 0 < z' < f(x, y), f the smooth-unioned caps field (the film, microns thick, is far below a
/// voxel and is left out). Each voxel in the narrow band gets d = max((z' - f) / |(1, grad f)|,
/// -z'), the first-order distance to the cap surface intersected with the distance to the flat
/// base; deeper inside, tiles of -background. Only the voxel columns within each drop's reach
/// are visited, so the work grows with the drops' volume in voxels, not with the pane.
///
/// Voxel centres sit at z' = (k + 1/2) voxel, so the base plane lies halfway between two voxel
/// rows and water thinner than a voxel (a bridge between drops) still has a voxel inside it.
#pragma once

#include <openvdb/openvdb.h>

#include "rivulet/field/aov_frame.h"
#include "rivulet/field/height_field.h"

namespace rivulet::io {

struct LevelSetOptions {
  double voxel_m = 0.25e-3;        ///< voxel edge (world units are metres)
  double half_width_voxels = 3.0;  ///< narrow band each side of the surface
  sim::DropsSide face = sim::DropsSide::Far;
  double glass_thickness_m = 5e-3;  ///< the far face is z = -glass_thickness
  bool velocity = false;            ///< also build the `velocity` grid
};

struct DropletGrids {
  openvdb::FloatGrid::Ptr droplets;  ///< level set, class GRID_LEVEL_SET, name "droplets"
  openvdb::Vec3SGrid::Ptr velocity;  ///< null unless requested; name "velocity"
};

/// The world transform of the level set: voxel `voxel_m`, voxel centres half a voxel off the
/// glass face named by `face`.
openvdb::math::Transform::Ptr droplet_transform(const LevelSetOptions& options);

/// Builds the grids of one frame (parallel over 8x8-column tiles). Throws ValueError for a
/// voxel size that is not positive and finite.
DropletGrids build_droplet_grids(const field::HeightField& field, const LevelSetOptions& options);

}  // namespace rivulet::io
