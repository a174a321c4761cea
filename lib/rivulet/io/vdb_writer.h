/// @file vdb_writer.h
/// @brief Writes one frame's OpenVDB file (DESIGN.md "Per-frame outputs"): the `droplets` level
/// set built from the water height field (vdb_level_set.h), optionally the `velocity` grid and
/// the `drops` points (vdb_points.h), with the AOV header's values as file and grid metadata
/// (rivulet/frame, rivulet/paneSize, rivulet/dropsSide, rivulet/glassThickness, rivulet/version,
/// rivulet/configHash, rivulet/commandLine, framesPerSecond); atomically. See docs/vdb-spec.md.
#pragma once

#include <string>
#include <vector>

#include "rivulet/field/height_field.h"
#include "rivulet/io/aov_header.h"
#include "rivulet/sim/droplet.h"
#include "rivulet/sim/surface_grid.h"

namespace rivulet::io {

struct VdbOptions {
  double voxel_m = 0.25e-3;        ///< --voxel-mm
  double half_width_voxels = 3.0;  ///< narrow band each side
  bool velocity = false;           ///< --vdb-velocity: also the `velocity` Vec3SGrid
  bool points = false;             ///< --vdb-points: also the `drops` PointDataGrid
  /// --vdb-names houdini: the velocity grid named `vel` and `pscale` (the contact radius, m) on
  /// the points, as Houdini's SOPs expect them (docs/vdb-spec.md).
  bool houdini_names = false;
};

/// Writes the frame of `field` to `path` (through core::AtomicFile). The glass face and the pane
/// come from `header`. Throws IoError naming the file, ValueError for a bad voxel size.
void write_vdb(const std::string& path, const field::HeightField& field, const AovHeader& header,
               const VdbOptions& options = {});

/// Same, building the height field from the drops on the pane (sim/on_pane.h: a drop that ran
/// off an edge is no water on the glass); the level set holds the drops, not the film.
void write_vdb(const std::string& path, const std::vector<sim::Droplet>& drops,
               const AovHeader& header, const VdbOptions& options = {});

}  // namespace rivulet::io
