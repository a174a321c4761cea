/// @file comp_job.h
/// @brief `rivulet comp` as a library call (DESIGN.md "Compositing"): a plate sequence, its AOVs
/// (and VDBs for raytrace), a frame list, and what to make; checks everything it can before the
/// first frame (frame ranges, missing frames, output paths), then renders each frame on its own
/// (trails read the AOVs of the N frames up to it), so a farm may split the frames any way.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "rivulet/comp/compositor.h"
#include "rivulet/comp/corner_pin.h"
#include "rivulet/comp/optics/drop_optics.h"
#include "rivulet/comp/pane_geometry.h"
#include "rivulet/comp/premultiplied_color.h"
#include "rivulet/comp/trails.h"

namespace rivulet::comp {

struct CompJob {
  std::string plate;             ///< pattern (plate.####.exr) or one file (a still)
  std::string plate_colorspace;  ///< required
  std::string plate_layer, plate_view;
  std::string missing_frames = "error";  ///< plate frames: error | black | hold
  std::string aov;                       ///< pattern
  std::string vdb;                       ///< pattern; needed by raytrace
  std::string out;                       ///< pattern
  std::optional<std::string> ocio;
  ColorTarget out_color;  ///< empty colorspace and display: the working space
  std::string frames;     ///< oiiotool frame list; empty: the AOVs' frames on disk
  CompMode mode = CompMode::Refract;
  std::optional<double> focal_mm, filmback_mm, fstop, focus_m;
  FitMode fit = FitMode::None;
  std::string corner_pin;  ///< file of four corners per frame (corner_pin.h); empty: none
  std::string holdout;     ///< matte sequence or still (holdout.h): alpha 1 = no drops there
  std::optional<std::string> drops_side;     ///< must match the AOV header when given
  std::optional<double> glass_thickness_mm;  ///< must match the AOV header when given
  double plate_distance_m = 10.0;
  std::string plate_depth;       ///< channel of the plate with depth (metres)
  std::string env;               ///< lat-long image the water reflects (`--env`); empty: uniform
  std::string env_colorspace;    ///< its colour space; empty: the working space
  TrailOptions trails{1, 0.07};  ///< frame blending, a stylised effect: off (1 frame) by default
  LookSettings look;
  OpticsSettings optics;
  int max_bounces = 8;
  /// Motion blur of the drops: the shutter interval in frames, centred on the frame (0.5 is a
  /// 180-degree shutter; 0: none). Uses the AOVs' forward and backward vectors only.
  double shutter = 0;
  LayerSet layers;
  bool out_half = true;
  /// OpenEXR compression of the output ("zip", "piz", "dwaa", ...); empty: the plate's when it
  /// is an EXR (ZIP when that is lossy and data layers are written), else ZIP.
  std::string compression;
  bool no_clobber = false;
  std::string json;  ///< the command's --json summary, checked with the other outputs; empty: none
  std::string command_line;
};

struct CompFrameReport {
  int frame = 0;
  std::string output;
  long wet_pixels = 0;
  double coc_px = 0;
  std::size_t triangles = 0;
  int trail_frames = 0;
  /// What the user should hear about this frame (NaN/Inf replaced after a colour conversion).
  std::vector<std::string> warnings;
  /// Seconds spent reading the plate, reading and blending the AOVs, building the optics (the
  /// mesh for raytrace), shading, and converting and writing the output.
  double plate_s = 0, water_s = 0, optics_s = 0, shade_s = 0, write_s = 0;
};

/// Everything checked and resolved before the first frame.
struct CompPlan {
  std::vector<int> frames;
  std::vector<int> aov_frames;                       ///< on disk
  std::vector<int> plate_frames;                     ///< on disk (empty for a still)
  std::shared_ptr<const CornerPinTrack> corner_pin;  ///< when --corner-pin is given
};

/// Checks the job (names, frame ranges, missing frames, outputs) without rendering. Throws the
/// error a user would see.
CompPlan plan_comp_job(const CompJob& job);

/// Renders every frame of the job; `on_frame` is called after each frame is written.
std::vector<CompFrameReport> run_comp_job(
    const CompJob& job, const std::function<void(const CompFrameReport&)>& on_frame = {});

}  // namespace rivulet::comp
