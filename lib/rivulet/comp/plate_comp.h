/// @file plate_comp.h
/// @brief One frame of `rivulet comp` on a plate already in memory (DESIGN.md "Compositing"
/// steps 1-8), for hosts that hand the plate over as pixels rather than as a file (the OpenFX
/// plugin): the water of a frame from its AOVs and trail history, the pane placed from the AOV
/// header, the optics of the mode, composite_frame, and the colour conversions around it. The
/// same steps, in the same order and with the same defaults, as run_comp_job (comp_job.h), so a
/// frame composited here equals the frame `rivulet comp` writes for the same inputs.
///
/// Reading is left to the caller (which may cache AOVs and meshes across calls): the functions
/// here only name the frames to read and read one of them.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "rivulet/color/color_system.h"
#include "rivulet/comp/compositor.h"
#include "rivulet/comp/optics/drop_optics.h"
#include "rivulet/comp/optics/droplet_mesh.h"
#include "rivulet/comp/pane_geometry.h"
#include "rivulet/comp/premultiplied_color.h"
#include "rivulet/comp/trails.h"
#include "rivulet/io/aov_reader.h"
#include "rivulet/sim/drops_side.h"

namespace rivulet::comp {

/// What `rivulet comp` is told about a frame besides its files (its options, CLI defaults).
struct PlateCompSettings {
  CompMode mode = CompMode::Refract;
  TrailOptions trails{12, 0.07};
  LookSettings look;
  OpticsSettings optics;  ///< optics.plate_distance_m is `--plate-distance-m`
  int max_bounces = 8;
  CameraSpec camera;  ///< focal, film back, f-stop; focus empty: the plate distance
  FitMode fit = FitMode::None;
  std::optional<sim::DropsSide> drops_side;  ///< must match the AOV header when given
  std::optional<double> glass_thickness_mm;  ///< must match the AOV header when given
  LayerSet layers;
};

/// The AOV frames the water of `frame` is blended from, oldest first, `frame` last: the N - 1
/// frames before it (trails), those before the first frame on disk left out.
std::vector<int> trail_history(int frame, const TrailOptions& trails,
                               const std::vector<int>& aov_frames_on_disk);

/// Reads the AOV channels the compositor shades from `path` (mask, thickness, N; wetness too
/// when `current`, the frame itself rather than its trail history). Throws IoError.
io::AovImage read_shading_aovs(const std::string& path, bool current);

/// The water to shade: `history` as trail_history orders it (the current frame last, with
/// wetness). Checks the settings' drops side and glass thickness against the current frame's
/// header (ValueError naming `aov_path`).
WaterField frame_water(const std::vector<const io::AovImage*>& history,
                       const PlateCompSettings& settings, const std::string& aov_path);

/// The mesh of a frame's `droplets` level set on the glass face its AOV header names.
std::shared_ptr<DropletMesh> droplet_mesh_for(const openvdb::FloatGrid& droplets,
                                              const io::AovHeader& header);

/// Composites `plate` (premultiplied, in the working space) through `water`; the pane from
/// `header` and the settings. `mesh` is needed by raytrace (UsageError without it).
CompResult composite_plate(const io::Plate& plate, const WaterField& water,
                           const io::AovHeader& header, const PlateCompSettings& settings,
                           std::shared_ptr<DropletMesh> mesh = nullptr);

/// Keeps the drops out where `holdout`'s alpha is 1 (a matte over the same display window;
/// alpha 0 outside its data window): there the beauty is `plate` (premultiplied, the working
/// space, as composited), the drops and trails layers are empty and the STMap is the identity;
/// between 0 and 1 it mixes linearly.
void apply_holdout(CompResult& result, const io::Plate& plate, const io::Plate& holdout,
                   const LayerSet& layers);

/// The whole frame as `rivulet comp` makes it: `plate` in `plate_colorspace` (premultiplied or
/// not, as its flags say) into the working space, composite_plate (then apply_holdout when a
/// `holdout` is given), and the beauty and layers into `target` (premultiplied). An empty
/// target colour space and display mean the plate's.
CompResult composite_plate_in(io::Plate plate, const color::ColorSystem& colors,
                              const std::string& plate_colorspace, ColorTarget target,
                              const WaterField& water, const io::AovHeader& header,
                              const PlateCompSettings& settings,
                              std::shared_ptr<DropletMesh> mesh = nullptr,
                              const io::Plate* holdout = nullptr);

}  // namespace rivulet::comp
