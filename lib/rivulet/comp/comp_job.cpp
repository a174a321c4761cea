// `rivulet comp` as a library call: checks, per-frame reading, shading and writing. See
// comp_job.h.
#include "rivulet/comp/comp_job.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <future>
#include <memory>
#include <set>

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFloatAttribute.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfInputFile.h>
#include <OpenEXR/ImfVecAttribute.h>
#include <fmt/format.h>

#include "rivulet/color/color_system.h"
#include "rivulet/comp/optics/droplet_mesh.h"
#include "rivulet/comp/optics/pinned_optics.h"
#include "rivulet/comp/optics/raytrace_optics.h"
#include "rivulet/core/atomic_file.h"
#include "rivulet/core/error.h"
#include "rivulet/core/frames.h"
#include "rivulet/core/version.h"
#include "rivulet/io/aov_reader.h"
#include "rivulet/io/comp_exr_writer.h"
#include "rivulet/io/droplets_vdb.h"
#include "rivulet/io/plate_reader.h"
#include "rivulet/io/plate_sequence.h"

namespace rivulet::comp {

namespace fs = std::filesystem;

std::string describe_frames(const std::vector<int>& frames) {
  if (frames.empty()) return "none";
  std::string out;
  std::size_t i = 0;
  while (i < frames.size()) {
    std::size_t j = i;
    while (j + 1 < frames.size() && frames[j + 1] == frames[j] + 1) ++j;
    if (!out.empty()) out += ',';
    out += j == i ? fmt::format("{}", frames[i]) : fmt::format("{}-{}", frames[i], frames[j]);
    i = j + 1;
  }
  return out;
}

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
  CameraSpec cam;
  auto float_attr = [&](std::initializer_list<const char*> names) -> std::optional<double> {
    for (const char* n : names) {
      const io::PlateAttribute* a = plate.find_attribute(n);
      if (!a || !a->value) continue;
      if (auto f = dynamic_cast<const Imf::FloatAttribute*>(a->value.get())) {
        if (f->value() > 0) return f->value();
      }
    }
    return std::nullopt;
  };
  if (job.focal_mm) {
    cam.focal_mm = *job.focal_mm;
  } else if (auto f = float_attr({"pinholeFocalLength", "effectiveFocalLength",
                                  "nominalFocalLength", "lensFocalLength", "focalLength"})) {
    cam.focal_mm = *f;
  }
  if (job.filmback_mm) {
    cam.filmback_mm = *job.filmback_mm;
  } else if (const io::PlateAttribute* a = plate.find_attribute("sensorOverallDimensions")) {
    if (auto v = dynamic_cast<const Imf::V2fAttribute*>(a->value.get())) {
      if (v->value().x > 0) cam.filmback_mm = v->value().x;
    }
  } else if (auto f = float_attr({"filmbackWidth", "sensorWidth"})) {
    cam.filmback_mm = *f;
  }
  cam.fstop = job.fstop;
  cam.focus_m = job.focus_m;
  if (!cam.focus_m) {
    if (auto f = float_attr({"focus"})) cam.focus_m = *f;
  }
  return cam;
}

// A plate channel holding depth in metres, over the plate's data window.
struct DepthPlane {
  io::PixelBox window;
  std::vector<float> z;
  double fallback_m = 10;
  double at(int x, int y) const {
    if (x < window.min_x || y < window.min_y || x > window.max_x || y > window.max_y) {
      return fallback_m;
    }
    const float v =
        z[static_cast<std::size_t>(y - window.min_y) * window.width() + (x - window.min_x)];
    return std::isfinite(v) && v > 0 ? v : fallback_m;
  }
};

DepthPlane read_depth(const std::string& path, const std::string& channel, double fallback_m) {
  DepthPlane d;
  d.fallback_m = fallback_m;
  try {
    Imf::InputFile in(path.c_str());
    if (!in.header().channels().findChannel(channel)) {
      std::string names;
      for (auto it = in.header().channels().begin(); it != in.header().channels().end(); ++it) {
        names += (names.empty() ? "" : ", ") + std::string(it.name());
      }
      throw IoError(fmt::format("plate '{}' has no depth channel '{}' (--plate-depth); it has: {}",
                                path, channel, names));
    }
    const Imath::Box2i dw = in.header().dataWindow();
    d.window = {dw.min.x, dw.min.y, dw.max.x, dw.max.y};
    d.z.assign(static_cast<std::size_t>(d.window.width() * d.window.height()), 0.0f);
    Imf::FrameBuffer fb;
    fb.insert(channel, Imf::Slice::Make(Imf::FLOAT, d.z.data(), dw, sizeof(float),
                                        sizeof(float) * d.window.width()));
    in.setFrameBuffer(fb);
    in.readPixels(dw.min.y, dw.max.y);
  } catch (const Error&) {
    throw;
  } catch (const std::exception& e) {
    throw IoError(fmt::format("reading depth '{}' of plate '{}': {}", channel, path, e.what()));
  }
  return d;
}

void premultiply(io::Plate& plate) {
  for (std::size_t i = 0; i < plate.rgba.size(); i += 4) {
    for (int k = 0; k < 3; ++k) plate.rgba[i + k] *= plate.rgba[i + 3];
  }
  plate.premultiplied = true;
}

std::string canonical_path(const std::string& p) {
  std::error_code ec;
  const fs::path abs = fs::weakly_canonical(fs::absolute(p), ec);
  return ec ? p : abs.string();
}

}  // namespace

CompPlan plan_comp_job(const CompJob& job) {
  if (job.plate.empty()) throw UsageError("--plate is required");
  if (job.plate_colorspace.empty()) throw UsageError("--plate-colorspace is required");
  if (job.aov.empty()) throw UsageError("--aov is required");
  if (job.out.empty()) throw UsageError("--out is required");
  if (job.mode == CompMode::raytrace && job.vdb.empty()) {
    throw UsageError("--mode raytrace needs --vdb (the droplets level sets of the sim)");
  }
  if (!job.corner_pin.empty() && job.fit != FitMode::none) {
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
  const auto out = core::FramePattern::parse(job.out);
  CompPlan plan;
  plan.aov_frames = aov.frames_on_disk();
  if (plate.has_token()) plan.plate_frames = plate.frames_on_disk();
  plan.frames = job.frames.empty() ? plan.aov_frames : core::parse_frame_list(job.frames);
  if (plan.frames.empty()) {
    throw FrameError(fmt::format("no AOV frames found for '{}'", job.aov));
  }
  if (!out.has_token() && plan.frames.size() > 1) {
    throw UsageError(fmt::format("--out '{}' has no frame token (####) but {} frames are asked for",
                                 job.out, plan.frames.size()));
  }
  if (!plate.has_token() && !fs::exists(job.plate)) {
    throw IoError(fmt::format("plate '{}' does not exist", job.plate));
  }
  const bool plate_gaps_ok =
      io::parse_missing_frames(job.missing_frames) != io::MissingFrames::error;
  std::vector<int> bad_plate, bad_aov;
  for (int f : plan.frames) {
    if (plate.has_token() && !plate_gaps_ok && !has(plan.plate_frames, f)) bad_plate.push_back(f);
    if (!has(plan.aov_frames, f)) bad_aov.push_back(f);
  }
  if (!bad_plate.empty() || !bad_aov.empty()) {
    const std::string asked = job.frames.empty() ? "the AOV frames" : "--frames " + job.frames;
    if (!bad_aov.empty() && bad_plate.empty() && !plan.aov_frames.empty() &&
        bad_aov.front() > plan.aov_frames.front() && bad_aov.back() < plan.aov_frames.back()) {
      throw FrameError(fmt::format(
          "AOV frame {} is missing: '{}' does not exist (the AOVs '{}' "
          "have frames {})",
          bad_aov.front(), aov.expand(bad_aov.front()), job.aov, describe_frames(plan.aov_frames)));
    }
    throw FrameError(fmt::format(
        "frame ranges do not match: the plate '{}' has frames {} and the AOVs '{}' have frames "
        "{}, but {} asks for {} (missing from the plate: {}; from the AOVs: {})",
        job.plate, plate.has_token() ? describe_frames(plan.plate_frames) : "(a still)", job.aov,
        describe_frames(plan.aov_frames), asked, describe_frames(plan.frames),
        describe_frames(bad_plate), describe_frames(bad_aov)));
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
                        h, f, aov.expand(h), describe_frames(plan.aov_frames)));
      }
    }
    if (job.mode == CompMode::raytrace) {
      const std::string v = core::FramePattern::parse(job.vdb).expand(f);
      if (!fs::exists(v)) {
        throw FrameError(fmt::format("VDB frame {} is missing: '{}' does not exist", f, v));
      }
    }
  }
  // Outputs: writable, never an input, and --no-clobber.
  std::set<std::string> inputs;
  for (int f : plan.frames) {
    inputs.insert(canonical_path(plate.expand(f)));
    inputs.insert(canonical_path(aov.expand(f)));
  }
  for (int f : plan.frames) {
    const std::string o = out.expand(f);
    if (inputs.count(canonical_path(o))) {
      throw UsageError(fmt::format("--out '{}' would overwrite the input '{}'", job.out, o));
    }
    if (job.no_clobber && fs::exists(o)) {
      throw IoError(fmt::format("output '{}' exists and --no-clobber is given", o));
    }
  }
  core::check_writable(out.expand(plan.frames.front()));  // makes the output folder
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
      job.mode == CompMode::raytrace ? core::FramePattern::parse(job.vdb) : core::FramePattern{};
  auto read_droplets_async = [&vdb_pat](int frame) {
    return std::async(std::launch::async, io::read_droplets_grid, vdb_pat.expand(frame));
  };
  if (job.mode == CompMode::raytrace) next_droplets = read_droplets_async(plan.frames.front());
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
  const io::PlateSequence plates(job.plate, describe_frames(plan.frames), plate_options);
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
      const std::string plate_path = plates.path_of(frame);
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
      if (job.drops_side && parse_drops_side(*job.drops_side) != header.drops_side) {
        throw ValueError(fmt::format("--drops-side {} differs from '{}' (rivulet/dropsSide = {})",
                                     *job.drops_side, aov_path,
                                     io::drops_side_name(header.drops_side)));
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
                                  pin ? FitMode::stretch : job.fit);

      OpticsSettings optics = job.optics;
      optics.plate_distance_m = job.plate_distance_m;
      DepthPlane depth;
      if (!job.plate_depth.empty()) {
        depth = read_depth(plate_path, job.plate_depth, job.plate_distance_m);
        optics.depth = [&depth, &disp](double px, double py) {
          return depth.at(static_cast<int>(std::floor(px)) + disp.min_x,
                          static_cast<int>(std::floor(py)) + disp.min_y);
        };
      }
      const OpticsContext context{geometry, water, optics};
      std::unique_ptr<DropOptics> drop_optics;
      std::shared_ptr<DropletMesh> mesh;
      if (job.mode == CompMode::raytrace) {
        const auto grid = droplets.get();
        const double face = header.drops_side == field::DropsFace::Far ? -glass.thickness_m : 0.0;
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

      const std::string out_space = target.display.empty()
                                        ? colors.canonical_name(target.colorspace)
                                        : target.display + " / " + target.view;
      io::ExrMetadata metadata;
      metadata.carried_from = &plate;
      metadata.carry_chromaticities =
          target.display.empty() &&
          colors.canonical_name(target.colorspace) == colors.canonical_name(job.plate_colorspace);
      metadata.strings = {{"oiio:ColorSpace", out_space},
                          {"rivulet/colorspace", out_space},
                          {"rivulet/commandLine", job.command_line},
                          {"rivulet/version", version()}};
      io::CompExrOptions exr;
      exr.alpha = plate.has_alpha;
      exr.half = job.out_half;
      io::write_comp_exr(report.output,
                         {&result.beauty, job.layers.drops ? &result.drops : nullptr,
                          job.layers.trails ? &result.trails : nullptr,
                          job.layers.stmap ? &result.stmap : nullptr},
                         metadata, exr);
      report.write_s = seconds_since(clock);
    });
    reports.push_back(report);
    if (on_frame) on_frame(report);
  }
  return reports;
}

}  // namespace rivulet::comp
