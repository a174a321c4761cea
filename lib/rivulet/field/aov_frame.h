/// @file aov_frame.h
/// @brief The per-frame AOVs of DESIGN.md "Per-frame outputs" as plain float planes, and the
/// rasteriser that derives them all from one HeightField (so mask, thickness and normals agree).
/// Conventions (docs/aov-spec.md): row 0 is the top of the pane; normals are world-space unit
/// vectors pointing from water to air, (0, 0, +1) on flat near-side water and (0, 0, -1) on the far
/// side, and the same flat normal where there is no water; mass is the thesis's Dmass map (10.2,
/// Algorithm 7): the mass of the drop covering the pixel; forward is the motion to the next frame
/// in pixels, v up (Nuke's convention), and backward the motion to the previous frame (the
/// drop's velocity over one frame, each way); id is the stable id of that same drop (0: none), as a
/// float (exact below 2^24), for the comp's Cryptomatte layer.
#pragma once

#include <array>
#include <cstddef>
#include <vector>

#include "rivulet/field/height_field.h"
#include "rivulet/field/raster_spec.h"
#include "rivulet/sim/drops_side.h"
#include "rivulet/sim/surface_grid.h"

namespace rivulet::field {

/// The AOV channels, in file order.
enum class AovChannel {
  Mask,
  Thickness,
  NormalX,
  NormalY,
  NormalZ,
  Wetness,
  Mass,
  Affinity,
  ForwardU,
  ForwardV,
  BackwardU,
  BackwardV,
  DropId,
};
inline constexpr std::size_t kAovChannelCount = 13;
/// Nuke-style channel names ("mask.Y", "N.X", "forward.u", ...), indexed by AovChannel.
inline constexpr std::array<const char*, kAovChannelCount> kAovChannelNames = {
    "mask.Y",     "thickness.Y", "N.X",       "N.Y",        "N.Z",        "wetness.Y", "mass.Y",
    "affinity.Y", "forward.u",   "forward.v", "backward.u", "backward.v", "id.Y"};

struct AovFrame {
  int width = 0, height = 0;
  std::array<std::vector<float>, kAovChannelCount> planes;  ///< width*height each, row 0 = top

  void resize(int w, int h);
  std::vector<float>& plane(AovChannel c) { return planes[static_cast<std::size_t>(c)]; }
  const std::vector<float>& plane(AovChannel c) const {
    return planes[static_cast<std::size_t>(c)];
  }
  float at(AovChannel c, int i, int j) const {
    return plane(c)[static_cast<std::size_t>(j) * width + i];
  }
};

struct AovOptions {
  sim::DropsSide face = sim::DropsSide::Far;
  double fps = 24;                     ///< frames per second (forward vectors)
  double mask_edge_px = 1.5;           ///< mask ramps 0 -> 1 over this distance inside a rim
  double wetness_reference_m = 10e-6;  ///< film thickness that reads as wetness 1
  double water_density_kg_m3 = 998.2;  ///< mass = density * volume (water at 20 C)
};

/// Rasterises every AOV of one frame (parallel over rows). `grid` supplies affinity (1 where
/// null); the film comes through `field`.
AovFrame rasterise_aovs(const HeightField& field, const sim::SurfaceGrid* grid,
                        const RasterSpec& raster, const AovOptions& options);
/// Same, into `frame`, reusing its planes' memory (every pixel of every plane is written).
void rasterise_aovs(const HeightField& field, const sim::SurfaceGrid* grid,
                    const RasterSpec& raster, const AovOptions& options, AovFrame& frame);

}  // namespace rivulet::field
