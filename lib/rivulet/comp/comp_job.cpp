// `rivulet comp` as a library call: checks, per-frame reading, shading and writing. See
// comp_job.h.
#include "rivulet/comp/comp_job.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <future>
#include <memory>

#include <OpenEXR/ImfStringAttribute.h>
#include <fmt/format.h>

#include "rivulet/color/color_system.h"
#include "rivulet/comp/comp_exr_writer.h"
#include "rivulet/comp/droplet_mesh.h"
#include "rivulet/comp/droplets_vdb.h"
#include "rivulet/comp/pinned_optics.h"
#include "rivulet/comp/raytrace_optics.h"
#include "rivulet/core/atomic_file.h"
#include "rivulet/core/error.h"
#include "rivulet/core/frames.h"
#include "rivulet/core/output_check.h"
#include "rivulet/core/version.h"
#include "rivulet/io/aov_reader.h"
#include "rivulet/io/plate_camera.h"
#include "rivulet/io/plate_reader.h"
#include "rivulet/io/plate_sequence.h"

namespace rivulet::comp {

namespace fs = std::filesystem;

namespace {

double seconds_since(std::chrono::steady_clock::time_point& t0) {
  const auto t1 = std::chrono::steady_clock::now();
  const double s = std::chrono::duration<double>(t1 - t0).count();
  t0 = t1;
  return s;
}

bool has(const std::vector<int>& sorted, int f) {
  return std::binary_search(sorted.begin(), sorted.end(), f);
}

// The frames of history before `frame` that trails need, oldest first, then `frame`.
std::vector<int> trail_frames(int frame, const TrailOptions& trails,
                              const std::vector<int>& aov_frames) {
  std::vector<int> out;
  const int first_on_disk = aov_frames.empty() ? frame : aov_frames.front();
  for (int f = frame - std::max(1, trails.frames) + 1; f < frame; ++f) {
    if (f >= first_on_disk) out.push_back(f);
  }
  out.push_back(frame);
  return out;
}

// Camera from the job, else from the plate's metadata, else 35 mm on a 36 mm back.
CameraSpec camera_for(const CompJob& job, const io::Plate& plate) {
  const io::PlateCamera meta = io::plate_camera(plate);
  CameraSpec cam;
  if (job.focal_mm) {
    cam.focal_mm = *job.focal_mm;
  } else if (meta.focal_mm) {
    cam.focal_mm = *meta.focal_mm;
  }
  if (job.filmback_mm) {
    cam.filmback_mm = *job.filmback_mm;
  } else if (meta.filmback_mm) {
    cam.filmback_mm = *meta.filmback_mm;
  }
  cam.fstop = job.fstop;
  cam.focus_m = job.focus_m ? job.focus_m : meta.focus_m;
  return cam;
}

// The plate's depth channel (metres, over its data window): the value at a pixel, or
// `fallback_m` outside the window and where it is not a positive finite number.
double depth_at(const io::Plate& plate, int x, int y, double fallback_m) {
  const io::PixelBox& w = plate.data_window;
  if (x < w.min_x || y < w.min_y || x > w.max_x || y > w.max_y) return fallback_m;
  const float v = plate.depth[static_cast<std::size_t>(y - w.min_y) * w.width() + (x - w.min_x)];
  return std::isfinite(v) && v > 0 ? v : fallback_m;
}

void premultiply(io::Plate& plate) {
  for (std::size_t i = 0; i < plate.rgba.size(); i += 4) {
    for (int k = 0; k < 3; ++k) plate.rgba[i + k] *= plate.rgba[i + 3];
  }
  plate.premultiplied = true;
}

// The one output check (core/output_check.h): every file the job reads, --out for every frame.
void check_comp_outputs(const CompJob& job, const CompPlan& plan) {
  const auto plate = core::FramePattern::parse(job.plate);
  std::vector<int> aov_frames;
  for (int f : plan.frames) {
    for (int h : trail_frames(f, job.trails, plan.aov_frames)) aov_frames.push_back(h);
  }
  core::RunFiles files;
  if (plate.has_token()) {
    files.input("--plate", plate, plan.frames);
  } else {
    files.input("--plate", job.plate);
  }
  files.input("--aov", core::FramePattern::parse(job.aov), aov_frames);
  if (job.mode == CompMode::Raytrace) {
    files.input("--vdb", core::FramePattern::parse(job.vdb), plan.frames);
  }
  files.input("--corner-pin", job.corner_pin).input("--env", job.env);
  if (job.ocio) files.input("--ocio", *job.ocio);
  files.output("--out", core::FramePattern::parse(job.out), plan.frames);
  files.check({job.no_clobber});
}

}  // namespace

CompPlan plan_comp_job(const CompJob& job) {
  if (job.plate.empty()) throw UsageError("--plate is required");
  if (job.plate_colorspace.empty()) throw UsageError("--plate-colorspace is required");
  if (job.aov.empty()) throw UsageError("--aov is required");
  if (job.out.empty()) throw UsageError("--out is required");
  if (job.mode == CompMode::Raytrace && job.vdb.empty()) {
    throw UsageError("--mode raytrace needs --vdb (the droplets level sets of the sim)");
  }
  if (!job.corner_pin.empty() && job.fit != FitMode::None) {
    throw UsageError("--corner-pin and --fit both place the pane: give one of them");
  }
  if (!job.out_color.display.empty() && job.out_color.view.empty()) {
    throw UsageError("--display needs --view");
  }
  if (!job.env.empty() && !fs::exists(job.env)) {
    throw IoError(fmt::format("--env '{}' does not exist", job.env));
  }
  const auto plate = core::FramePattern::parse(job.plate);
  const auto aov = core::FramePattern::parse(job.aov);
  CompPlan plan;
  plan.aov_frames = aov.frames_on_disk();
  if (plate.has_token()) plan.plate_frames = plate.frames_on_disk();
  plan.frames = job.frames.empty() ? plan.aov_frames : core::parse_frame_list(job.frames);
  if (plan.frames.empty()) {
    throw FrameError(fmt::format("no AOV frames found for '{}'", job.aov));
  }
  core::output_pattern("--out", job.out, plan.frames.size());
  if (!plate.has_token() && !fs::exists(job.plate)) {
    throw IoError(fmt::format("plate '{}' does not exist", job.plate));
  }
  const bool plate_gaps_ok =
      io::parse_missing_frames(job.missing_frames) != io::MissingFrames::Error;
  std::vector<int> bad_plate, bad_aov;
  for (int f : plan.frames) {
    if (plate.has_token() && !plate_gaps_ok && !has(plan.plate_frames, f)) bad_plate.push_back(f);
    if (!has(plan.aov_frames, f)) bad_aov.push_back(f);
  }
  if (!bad_plate.empty() || !bad_aov.empty()) {
    const std::string asked = job.frames.empty() ? "the AOV frames" : "--frames " + job.frames;
    if (!bad_aov.empty() && bad_plate.empty() && !plan.aov_frames.empty() &&
        bad_aov.front() > plan.aov_frames.front() && bad_aov.back() < plan.aov_frames.back()) {
      throw FrameError(
          fmt::format("AOV frame {} is missing: '{}' does not exist (the AOVs '{}' "
                      "have frames {})",
                      bad_aov.front(), aov.expand(bad_aov.front()), job.aov,
                      core::describe_frames(plan.aov_frames)));
    }
    throw FrameError(fmt::format(
        "frame ranges do not match: the plate '{}' has frames {} and the AOVs '{}' have frames "
        "{}, but {} asks for {} (missing from the plate: {}; from the AOVs: {})",
        job.plate, plate.has_token() ? core::describe_frames(plan.plate_frames) : "(a still)",
        job.aov, core::describe_frames(plan.aov_frames), asked, core::describe_frames(plan.frames),
        core::describe_frames(bad_plate), core::describe_frames(bad_aov)));
  }
  if (!job.corner_pin.empty()) {
    plan.corner_pin = std::make_shared<const CornerPinTrack>(CornerPinTrack::read(job.corner_pin));
    for (int f : plan.frames) plan.corner_pin->corners(f);  // every frame pinned
  }
  for (int f : plan.frames) {
    for (int h : trail_frames(f, job.trails, plan.aov_frames)) {
      if (!has(plan.aov_frames, h)) {
        throw FrameError(
            fmt::format("AOV frame {} (for the trails of frame {}) is missing: '{}' "
                        "does not exist (the AOVs have frames {})",
                        h, f, aov.expand(h), core::describe_frames(plan.aov_frames)));
      }
    }
    if (job.mode == CompMode::Raytrace) {
      const std::string v = core::FramePattern::parse(job.vdb).expand(f);
      if (!fs::exists(v)) {
        throw FrameError(fmt::format("VDB frame {} is missing: '{}' does not exist", f, v));
      }
    }
  }
  check_comp_outputs(job, plan);
  return plan;
}

std::vector<CompFrameReport> run_comp_job(
    const CompJob& job, const std::function<void(const CompFrameReport&)>& on_frame) {
  const CompPlan plan = plan_comp_job(job);
  // OpenVDB reads a grid on one thread: each frame's level set is read beside other work (the
  // first beside the set-up and the plate and AOV reads, the next while this frame is shaded).
  // A pending read is waited for by its future's destructor on every way out.
  std::future<openvdb::FloatGrid::Ptr> next_droplets;
  const auto vdb_pat =
      job.mode == CompMode::Raytrace ? core::FramePattern::parse(job.vdb) : core::FramePattern{};
  auto read_droplets_async = [&vdb_pat](int frame) {
    return std::async(std::launch::async, read_droplets_grid, vdb_pat.expand(frame));
  };
  if (job.mode == CompMode::Raytrace) next_droplets = read_droplets_async(plan.frames.front());
  const color::ColorSystem colors = color::ColorSystem::load(job.ocio);
  colors.require_colorspace(job.plate_colorspace);
  const std::string working = colors.scene_linear();
  ColorTarget target = job.out_color;
  if (target.display.empty() && target.colorspace.empty()) target.colorspace = working;
  if (!target.display.empty()) {
    colors.require_display_view(target.display, target.view);
  } else {
    colors.require_colorspace(target.colorspace);
  }
  LookSettings look_base = job.look;
  if (!job.env.empty()) {
    const std::string env_space = job.env_colorspace.empty() ? working : job.env_colorspace;
    colors.require_colorspace(env_space);
    io::Plate env = io::read_plate(job.env);
    convert_premultiplied(env, false, colors, env_space, ColorTarget{working, "", ""});
    look_base.environment = std::make_shared<const EnvironmentMap>(env);
  }
  io::PlateSequenceOptions plate_options;
  plate_options.read.selection.layer = job.plate_layer;
  plate_options.read.selection.view = job.plate_view;
  plate_options.missing = io::parse_missing_frames(job.missing_frames);
  plate_options.read.selection.depth = job.plate_depth;
  const io::PlateSequence plates(job.plate, plan.frames, plate_options);
  const auto aov_pat = core::FramePattern::parse(job.aov);
  const auto out_pat = core::FramePattern::parse(job.out);
  const std::vector<field::AovChannel> shade_channels = {
      field::AovChannel::Mask, field::AovChannel::Thickness, field::AovChannel::NormalX,
      field::AovChannel::NormalY, field::AovChannel::NormalZ};
  std::vector<CompFrameReport> reports;
  for (std::size_t index = 0; index < plan.frames.size(); ++index) {
    const int frame = plan.frames[index];
    CompFrameReport report;
    report.frame = frame;
    report.output = out_pat.expand(frame);
    with_context(fmt::format("frame {}", frame), [&] {
      auto clock = std::chrono::steady_clock::now();
      std::future<openvdb::FloatGrid::Ptr> droplets = std::move(next_droplets);
      io::Plate plate = plates.read(frame);
      const bool premultiplied = plate.has_alpha && plate.premultiplied;
      convert_premultiplied(plate, premultiplied, colors, job.plate_colorspace,
                            ColorTarget{working, "", ""});
      if (plate.has_alpha && !plate.premultiplied) premultiply(plate);
      report.plate_s = seconds_since(clock);

      // The water: this frame's AOVs (with wetness) and the trail history before it.
      const std::vector<int> history = trail_frames(frame, job.trails, plan.aov_frames);
      std::vector<io::AovImage> aovs;
      aovs.reserve(history.size());
      for (int h : history) {
        std::vector<field::AovChannel> channels = shade_channels;
        if (h == frame) channels.push_back(field::AovChannel::Wetness);
        aovs.push_back(io::read_aov_exr(aov_pat.expand(h), channels));
      }
      const io::AovHeader header = aovs.back().header;
      const std::string aov_path = aov_pat.expand(frame);
      if (job.drops_side && sim::parse_drops_side(*job.drops_side) != header.drops_side) {
        throw ValueError(fmt::format("--drops-side {} differs from '{}' (rivulet/dropsSide = {})",
                                     *job.drops_side, aov_path,
                                     sim::drops_side_name(header.drops_side)));
      }
      if (job.glass_thickness_mm &&
          std::abs(*job.glass_thickness_mm * 1e-3 - header.glass_thickness_m) > 1e-9) {
        throw ValueError(fmt::format(
            "--glass-thickness-mm {} differs from '{}' (rivulet/glassThickness = {} mm)",
            *job.glass_thickness_mm, aov_path, header.glass_thickness_m * 1e3));
      }
      std::vector<const field::AovFrame*> earlier;
      for (std::size_t i = 0; i + 1 < aovs.size(); ++i) earlier.push_back(&aovs[i].frame);
      const WaterField water = blend_water(std::move(aovs.back().frame), earlier, job.trails,
                                           header.pane_width_m, header.pane_height_m);
      report.trail_frames = static_cast<int>(history.size());
      report.water_s = seconds_since(clock);

      GlassSpec glass;
      glass.pane_width_m = header.pane_width_m;
      glass.pane_height_m = header.pane_height_m;
      glass.thickness_m = header.glass_thickness_m;
      glass.side = header.drops_side;
      const io::PixelBox& disp = plate.display_window;
      // With a corner pin the drops are traced in a frame the pane fills, as wide as the plate.
      std::optional<Homography> pin;
      int frame_w = static_cast<int>(disp.width()), frame_h = static_cast<int>(disp.height());
      if (plan.corner_pin) {
        frame_h = std::max(
            1, static_cast<int>(std::lround(frame_w * glass.pane_height_m / glass.pane_width_m)));
        pin = plan.corner_pin->homography(frame, frame_w, frame_h, disp.height());
      }
      const PaneGeometry geometry(frame_w, frame_h, glass, camera_for(job, plate),
                                  pin ? FitMode::Stretch : job.fit);

      OpticsSettings optics = job.optics;
      optics.plate_distance_m = job.plate_distance_m;
      if (!job.plate_depth.empty()) {
        optics.depth = [&plate, &disp, fallback_m = job.plate_distance_m](double px, double py) {
          return depth_at(plate, static_cast<int>(std::floor(px)) + disp.min_x,
                          static_cast<int>(std::floor(py)) + disp.min_y, fallback_m);
        };
      }
      const OpticsContext context{geometry, water, optics};
      std::unique_ptr<DropOptics> drop_optics;
      std::shared_ptr<DropletMesh> mesh;
      if (job.mode == CompMode::Raytrace) {
        const auto grid = droplets.get();
        const double face = header.drops_side == sim::DropsSide::Far ? -glass.thickness_m : 0.0;
        mesh = std::make_shared<DropletMesh>(*grid, face);
        report.triangles = mesh->triangle_count();
        if (index + 1 < plan.frames.size()) {
          next_droplets = read_droplets_async(plan.frames[index + 1]);
        }
        drop_optics = std::make_unique<RaytraceOptics>(context, mesh, job.max_bounces);
      } else {
        drop_optics = make_drop_optics(job.mode, context);
      }
      std::unique_ptr<PinnedOptics> pinned;
      if (pin) pinned = std::make_unique<PinnedOptics>(*drop_optics, *pin);
      report.optics_s = seconds_since(clock);
      LookSettings look = look_base;
      look.focus_m = geometry.camera().focus_m.value_or(job.plate_distance_m);
      CompResult result = composite_frame(plate, water, geometry, pinned ? *pinned : *drop_optics,
                                          look, job.layers, pin ? &*pin : nullptr);
      report.wet_pixels = result.wet_pixels;
      report.coc_px = result.coc_px;
      report.shade_s = seconds_since(clock);

      convert_premultiplied(result.beauty, true, colors, working, target);
      if (job.layers.drops) convert_premultiplied(result.drops, true, colors, working, target);
      if (job.layers.trails) convert_premultiplied(result.trails, true, colors, working, target);

      Imf::Header out_header;
      const std::string out_space = target.display.empty()
                                        ? colors.canonical_name(target.colorspace)
                                        : target.display + " / " + target.view;
      const bool same_space =
          target.display.empty() &&
          colors.canonical_name(target.colorspace) == colors.canonical_name(job.plate_colorspace);
      io::copy_metadata_to(plate, out_header, same_space);
      out_header.insert("oiio:ColorSpace", Imf::StringAttribute(out_space));
      out_header.insert("rivulet/colorspace", Imf::StringAttribute(out_space));
      out_header.insert("rivulet/commandLine", Imf::StringAttribute(job.command_line));
      out_header.insert("rivulet/version", Imf::StringAttribute(version()));
      CompExrOptions exr;
      exr.alpha = plate.has_alpha;
      exr.half = job.out_half;
      write_comp_exr(report.output, result, job.layers, out_header, exr);
      report.write_s = seconds_since(clock);
    });
    reports.push_back(report);
    if (on_frame) on_frame(report);
  }
  return reports;
}

}  // namespace rivulet::comp
