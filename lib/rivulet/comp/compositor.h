/// @file compositor.h
/// @brief One frame of the comp (DESIGN.md "Compositing" steps 4-8, in the working space): the
/// wet film as a thin refracting layer of water (water_film.h) with its soft blur, fog that the
/// water clears, the drops through the chosen DropOptics (sampled through a mip pyramid, since
/// drops minify the scene strongly) with Fresnel reflection, highlights and tint, defocus, and the
/// optional layers (drops-only and trails-only premultiplied RGBA, and the STMap of the refraction
/// in Nuke's convention).
///
/// The plate comes in premultiplied (as OpenEXR stores it) and in the working space; colour
/// conversion and un/re-premultiplication around it are the caller's (comp_job.h).
#pragma once

#include <array>
#include <memory>
#include <optional>
#include <vector>

#include "rivulet/comp/environment_map.h"
#include "rivulet/comp/image/homography.h"
#include "rivulet/comp/image/pixel_boxes.h"
#include "rivulet/comp/motion_vectors.h"
#include "rivulet/comp/optics/drop_optics.h"
#include "rivulet/comp/pane_geometry.h"
#include "rivulet/comp/water_field.h"

namespace rivulet::comp {

struct LookSettings {
  std::optional<std::array<float, 3>> tint;  ///< transmission per millimetre of water (RGB)
  double fog = 0;                            ///< 0-1 condensation density
  double film_strength = 1;                  ///< scale of the film's refraction and scatter
  double film_blur_px = 6;                   ///< blur of fully wet film
  double film_distort_px = 2;                ///< fBm ripple of fully wet film, on top
  double plate_distance_m = 10;              ///< the scene's distance, for the film's refraction
  std::array<float, 3> environment_rgb{0.03f, 0.03f, 0.03f};  ///< what the water reflects
  std::shared_ptr<const EnvironmentMap> environment;  ///< `--env`; environment_rgb when empty
  double highlight_intensity = 4;                     ///< light seen in specular highlights
  double focus_m = 10;                                ///< focus distance for defocus
  bool defocus = true;                                ///< blur drops by the circle of confusion
  double shutter = 0;  ///< motion blur of the drops: the shutter interval in frames (0: none)
  std::shared_ptr<const PaneMotion> motion;  ///< the drops' motion (shutter, motion layers)
};

struct LayerSet {
  bool drops = false;
  bool trails = false;
  bool stmap = false;
  bool motion = false;       ///< forward and backward motion in plate pixels (needs look.motion)
  bool cryptomatte = false;  ///< per-drop ids (cryptomatte.h), made by the comp job
};

struct CompResult {
  io::Plate beauty;          ///< premultiplied RGBA over `beauty.data_window`
  io::Plate drops;           ///< when requested: drops only, premultiplied (A = coverage)
  io::Plate trails;          ///< when requested: trails only, premultiplied
  std::vector<float> stmap;  ///< when requested: s, t per pixel of beauty.data_window
  /// When requested: PlateMotion's six floats (forward u, v, A, backward u, v, A) per pixel of
  /// beauty.data_window, in plate pixels (v up); 0 where no drop moves.
  std::vector<float> motion;
  double coc_px = 0;    ///< defocus applied to the drops
  long wet_pixels = 0;  ///< pixels with water coverage
};

/// The pixels (absolute coordinates) the water or film can change, for a plate whose display
/// window is `display`: empty for a dry pane. With a corner pin, `pin` maps the geometry's
/// (virtual) pixel coordinates onto the plate's.
io::PixelBox wet_window(const WaterField& water, const PaneGeometry& geometry,
                        const io::PixelBox& display, double margin_px,
                        const Homography* pin = nullptr);

/// Composites one frame. `plate` is premultiplied, in the working space. The output data window
/// holds the plate's data window and every pixel the water touches (all of the display window
/// with fog). With a corner pin, `geometry` is the pane's virtual frame, `pin` maps it onto the
/// plate and `optics` traces plate pixels (PinnedOptics).
CompResult composite_frame(const io::Plate& plate, const WaterField& water,
                           const PaneGeometry& geometry, const DropOptics& optics,
                           const LookSettings& look, const LayerSet& layers,
                           const Homography* pin = nullptr);

}  // namespace rivulet::comp
