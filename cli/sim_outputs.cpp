// Per-frame outputs of `rivulet sim` (DESIGN.md "Per-frame outputs"): AOV EXRs from the field
// rasteriser, VDB level sets from the same height field.
#include "cli/sim_outputs.h"

#include <cmath>

#include <fmt/format.h>

#include "rivulet/core/error.h"
#include "rivulet/core/version.h"
#include "rivulet/field/height_field.h"
#include "rivulet/sim/on_pane.h"

namespace rivulet::cli {

namespace {

constexpr int kMaxResolution = 32768;
constexpr int kDefaultWidth = 1024;
constexpr double kDefaultVoxelMm = 0.25;
// Below 0.02 mm OpenVDB refuses the transform (the cube of the voxel size, its scale's
// determinant, falls under its 1e-15 tolerance: "Non-zero scale values required").
constexpr double kMinVoxelMm = 0.02, kMaxVoxelMm = 100;

}  // namespace

std::pair<int, int> parse_resolution(const std::string& option, const std::string& text) {
  int w = 0, h = 0;
  char x = 0, extra = 0;
  if (std::sscanf(text.c_str(), "%d%c%d%c", &w, &x, &h, &extra) != 3 || (x != 'x' && x != 'X') ||
      w <= 0 || h <= 0 || w > kMaxResolution || h > kMaxResolution)
    throw UsageError(
        fmt::format("{} '{}': expected WIDTHxHEIGHT in pixels (1 to {}), e.g. 2048x1152", option,
                    text, kMaxResolution));
  return {w, h};
}

void add_sim_output_options(CLI::App& cmd, SimOutputOptions& o) {
  cmd.add_option("--aov", o.aov, "AOV EXR pattern, one file a frame, e.g. out/drops.####.exr");
  cmd.add_option("--resolution", o.resolution,
                 "AOV raster WIDTHxHEIGHT (default: 1024 wide, the pane's aspect)");
  cmd.add_option("--compression", o.compression,
                 "AOV EXR compression: zip (default), zips, piz, rle, none (lossless only)");
  cmd.add_option(
      "--vdb", o.vdb,
      "VDB pattern, one file a frame, e.g. out/drops.####.vdb: the `droplets` level set");
  cmd.add_option("--voxel-mm", o.voxel_mm, "VDB voxel size in millimetres (default 0.25)");
  cmd.add_flag("--vdb-velocity", o.vdb_velocity, "Also write the `velocity` grid into the VDB");
  cmd.add_flag("--vdb-points", o.vdb_points,
               "Also write the drops as OpenVDB points (`drops`: P, v, volume, id) into the VDB");
  cmd.add_option("--vdb-names", o.vdb_names,
                 "Grid and attribute names: rivulet (velocity; P, v, volume, id) or houdini (vel; "
                 "P, v, volume, id, pscale)")
      ->check(CLI::IsMember({"rivulet", "houdini"}));
  cmd.add_flag("--no-clobber", o.no_clobber, "Refuse to overwrite existing output files");
}

SimOutputContext output_context_of(const sim::SimParams& p) {
  SimOutputContext c;
  c.pane_width_m = p.pane.width_m;
  c.pane_height_m = p.pane.height_m;
  c.drops_side = p.pane.drops_side;
  c.glass_thickness_m = p.pane.glass_thickness_m;
  c.fps = p.time.fps;
  return c;
}

SimOutputs::SimOutputs(SimOutputOptions options, SimOutputContext context,
                       const std::vector<int>& frames)
    : options_(std::move(options)), context_(std::move(context)) {
  setup_vdb(frames);
  if (options_.aov.empty()) {
    if (!options_.resolution.empty())
      throw UsageError("--resolution is given but no --aov to write at that resolution");
    return;
  }
  if (!(context_.pane_width_m > 0) || !(context_.pane_height_m > 0))
    throw UsageError(fmt::format("--aov: the pane is {} x {} m; it needs a positive size",
                                 context_.pane_width_m, context_.pane_height_m));
  compression_ = io::parse_aov_compression(options_.compression);
  if (options_.resolution.empty()) {
    width_ = kDefaultWidth;
    height_ = std::max(1, static_cast<int>(std::lround(kDefaultWidth * context_.pane_height_m /
                                                       context_.pane_width_m)));
  } else {
    std::tie(width_, height_) = parse_resolution("--resolution", options_.resolution);
  }
  aov_ = core::output_pattern("--aov", options_.aov, frames.size());
}

void SimOutputs::add_outputs(core::RunFiles& files, const std::vector<int>& frames) const {
  if (aov_) files.output("--aov", *aov_, frames);
  if (vdb_) files.output("--vdb", *vdb_, frames);
}

void SimOutputs::setup_vdb(const std::vector<int>& frames) {
  if (options_.vdb.empty()) {
    if (options_.voxel_mm || options_.vdb_velocity || options_.vdb_points ||
        !options_.vdb_names.empty())
      throw UsageError("--voxel-mm, --vdb-velocity, --vdb-points and --vdb-names need --vdb");
    return;
  }
  const double voxel_mm = options_.voxel_mm.value_or(kDefaultVoxelMm);
  if (!(voxel_mm >= kMinVoxelMm && voxel_mm <= kMaxVoxelMm))
    throw UsageError(fmt::format("--voxel-mm {}: expected a voxel size from {} to {} mm", voxel_mm,
                                 kMinVoxelMm, kMaxVoxelMm));
  vdb_options_.voxel_m = voxel_mm * 1e-3;
  vdb_options_.velocity = options_.vdb_velocity;
  vdb_options_.points = options_.vdb_points;
  vdb_options_.houdini_names = options_.vdb_names == "houdini";
  vdb_ = core::output_pattern("--vdb", options_.vdb, frames.size());
}

void SimOutputs::write_frame(const std::vector<sim::Droplet>& drops, const sim::SurfaceGrid& grid,
                             const sim::FilmLayer& film, double merge_blend, int frame) {
  if (!any()) return;
  const std::vector<sim::Droplet> on_glass =
      sim::drops_on_pane(drops, context_.pane_width_m, context_.pane_height_m);
  field::HeightFieldOptions options;
  options.blend_fraction = merge_blend;
  const field::HeightField height(on_glass, &film, options);
  const io::AovHeader h = header_of(frame);
  if (vdb_) io::write_vdb(vdb_->expand(frame), height, h, vdb_options_);
  if (!aov_) return;
  field::AovOptions ao;
  ao.face = context_.drops_side;
  ao.fps = context_.fps;
  const field::RasterSpec raster{width_, height_, context_.pane_width_m, context_.pane_height_m};
  field::rasterise_aovs(height, &grid, raster, ao, planes_);
  io::write_aov_exr(aov_->expand(frame), planes_, h, compression_);
}

std::string SimOutputs::frame_path(int frame) const {
  if (aov_) return aov_->expand(frame);
  if (vdb_) return vdb_->expand(frame);
  return {};
}

io::AovHeader SimOutputs::header_of(int frame) const {
  io::AovHeader h;
  h.frame = frame;
  h.fps = context_.fps;
  h.pane_width_m = context_.pane_width_m;
  h.pane_height_m = context_.pane_height_m;
  h.drops_side = context_.drops_side;
  h.glass_thickness_m = context_.glass_thickness_m;
  h.version = rivulet::version();
  h.config_hash = context_.config_hash;
  h.command_line = context_.command_line;
  return h;
}

nlohmann::json SimOutputs::summary() const {
  nlohmann::json j = nlohmann::json::object();
  if (aov_) {
    j["aov"] = aov_->text();
    j["resolution"] = {width_, height_};
    j["compression"] = io::aov_compression_name(compression_);
  }
  if (vdb_) {
    j["vdb"] = vdb_->text();
    j["voxelMm"] = vdb_options_.voxel_m * 1e3;
    j["vdbVelocity"] = vdb_options_.velocity;
    j["vdbPoints"] = vdb_options_.points;
    j["vdbNames"] = vdb_options_.houdini_names ? "houdini" : "rivulet";
  }
  return j;
}

}  // namespace rivulet::cli
