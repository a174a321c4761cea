// `rivulet comp` as a library call (DESIGN.md "Compositing"): after the plan (comp_plan.cpp),
// each frame rendered alone in named steps: read the plate, read the water, set up the optics,
// shade, write. See comp_job.h.
#include "rivulet/comp/comp_job.h"
#include "rivulet/comp/comp_plan.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <future>
#include <memory>

#include <fmt/format.h>

#include "rivulet/color/color_system.h"
#include "rivulet/color/primaries.h"
#include "rivulet/comp/cryptomatte.h"
#include "rivulet/comp/holdout.h"
#include "rivulet/comp/optics/droplet_mesh.h"
#include "rivulet/comp/optics/pinned_optics.h"
#include "rivulet/comp/optics/raytrace_optics.h"
#include "rivulet/comp/run_consistency.h"
#include "rivulet/core/atomic_file.h"
#include "rivulet/core/error.h"
#include "rivulet/core/frames.h"
#include "rivulet/core/version.h"
#include "rivulet/io/aov_reader.h"
#include "rivulet/io/comp_exr_writer.h"
#include "rivulet/io/droplets_vdb.h"
#include "rivulet/io/exr_info.h"
#include "rivulet/io/plate_camera.h"
#include "rivulet/io/plate_reader.h"
#include "rivulet/io/plate_sequence.h"

namespace rivulet::comp {

namespace {

double seconds_since(std::chrono::steady_clock::time_point& t0) {
  const auto t1 = std::chrono::steady_clock::now();
  const double s = std::chrono::duration<double>(t1 - t0).count();
  t0 = t1;
  return s;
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

// The `--env` image, read as plates are; its errors name it as what it is, not as a plate.
io::Plate read_environment(const std::string& path) {
  try {
    return io::read_plate(path);
  } catch (const IoError& e) {
    std::string message = e.message();
    const std::string plate = "plate '";
    if (message.rfind(plate, 0) == 0) message = "--env image '" + message.substr(plate.size());
    throw IoError(message);
  }
}

// What every frame of a job shares, set up once after the plan: the colour system and the
// output target (both checked), the look with its environment, the plate sequence, the names.
class JobSetup {
 public:
  JobSetup(const CompJob& job, const CompPlan& plan)
      : colors(color::ColorSystem::load(job.ocio)),
        working(working_space(job, colors)),
        target(output_target(job, colors, working)),
        look(look_with_environment(job, colors, working)),
        plates(job.plate, plan.frames, plate_options(job)),
        aov(core::FramePattern::parse(job.aov)),
        out(core::FramePattern::parse(job.out)) {}

  const color::ColorSystem colors;
  const std::string working;
  const ColorTarget target;
  const LookSettings look;
  const io::PlateSequence plates;
  const core::FramePattern aov, out;

 private:
  static std::string working_space(const CompJob& job, const color::ColorSystem& colors) {
    colors.require_colorspace(job.plate_colorspace);
    return colors.scene_linear();
  }
  static ColorTarget output_target(const CompJob& job, const color::ColorSystem& colors,
                                   const std::string& working) {
    ColorTarget target = job.out_color;
    if (target.display.empty() && target.colorspace.empty()) target.colorspace = working;
    if (!target.display.empty()) {
      colors.require_display_view(target.display, target.view);
    } else {
      colors.require_colorspace(target.colorspace);
    }
    return target;
  }
  static LookSettings look_with_environment(const CompJob& job, const color::ColorSystem& colors,
                                            const std::string& working) {
    LookSettings look = job.look;
    if (!job.env.empty()) {
      const std::string env_space = job.env_colorspace.empty() ? working : job.env_colorspace;
      colors.require_colorspace(env_space);
      io::Plate env = read_environment(job.env);
      convert_premultiplied(env, false, colors, env_space, ColorTarget{working, "", ""});
      look.environment = std::make_shared<const EnvironmentMap>(env);
    }
    return look;
  }
  static io::PlateSequenceOptions plate_options(const CompJob& job) {
    io::PlateSequenceOptions options;
    options.read.selection.layer = job.plate_layer;
    options.read.selection.view = job.plate_view;
    options.missing = io::parse_missing_frames(job.missing_frames);
    options.read.selection.depth = job.plate_depth;
    return options;
  }
};

// The face of the glass the drops of an AOV header sit on: 0 near side, -thickness far side.
double drops_face_z(const io::AovHeader& header) {
  return header.drops_side == sim::DropsSide::Far ? -header.glass_thickness_m : 0.0;
}

// A frame's droplets level set and its mesh on the glass face its AOV header names.
struct FrameDroplets {
  openvdb::FloatGrid::Ptr grid;
  std::shared_ptr<DropletMesh> mesh;
  double face_z = 0;
};

// The droplets level set of each frame for raytrace, read and meshed beside other work: OpenVDB
// reads a grid on one thread, and the mesh needs only the grid and the glass face (from the
// frame's AOV header), so the first frame's is read and meshed beside the set-up and the first
// plate and AOV reads, the next one's while this frame is written. A pending read is waited for
// by its future's destructor on every way out.
class DropletsPrefetch {
 public:
  DropletsPrefetch(const CompJob& job, const CompPlan& plan)
      : frames_(plan.frames),
        raytrace_(job.mode == CompMode::Raytrace),
        vdb_(raytrace_ ? core::FramePattern::parse(job.vdb) : core::FramePattern{}),
        aov_(core::FramePattern::parse(job.aov)) {}
  /// Starts reading and meshing the level set of frames[index] (nothing past the last frame or
  /// without raytrace).
  void start(std::size_t index) {
    if (raytrace_ && index < frames_.size()) {
      pending_ = std::async(std::launch::async,
                            [vdb = vdb_.expand(frames_[index]), aov = aov_.expand(frames_[index])] {
                              FrameDroplets d;
                              d.grid = io::read_droplets_grid(vdb);
                              d.face_z = drops_face_z(io::read_aov_header(aov));
                              d.mesh = std::make_shared<DropletMesh>(*d.grid, d.face_z);
                              return d;
                            });
    }
  }
  /// The level set and mesh started last (empty without raytrace).
  FrameDroplets take() { return raytrace_ ? pending_.get() : FrameDroplets{}; }

 private:
  const std::vector<int>& frames_;
  bool raytrace_;
  core::FramePattern vdb_, aov_;
  std::future<FrameDroplets> pending_;
};

// A warning for `count` NaN/Inf values that converting `what` from `from` to `to` made.
void warn_nonfinite(std::vector<std::string>& warnings, long count, const std::string& what,
                    const std::string& from, const std::string& to) {
  if (count <= 0) return;
  warnings.push_back(fmt::format(
      "converting {} from '{}' to '{}' gave {} NaN/Inf values, replaced (NaN by 0, Inf by "
      "65504); is '{}' the right colour space?",
      what, from, to, count, from));
}

// The holdout of a frame: its matte, and the plate as read (premultiplied) when the output is
// in the plate's space, so that the held-out pixels come back exactly.
struct FrameHoldout {
  std::optional<HoldoutMatte> matte;
  std::optional<io::Plate> plate_as_read;
};

// The plate of `frame` in the working space, premultiplied; with a holdout, its matte.
io::Plate read_working_plate(const CompJob& job, const JobSetup& setup, int frame,
                             std::vector<std::string>& warnings, FrameHoldout& holdout) {
  io::Plate plate = setup.plates.read(frame);
  if (!job.holdout.empty()) {
    const auto pattern = core::FramePattern::parse(job.holdout);
    const io::Plate image =
        with_context("--holdout", [&] { return io::read_plate(pattern.expand(frame)); });
    holdout.matte = holdout_matte(image, plate.display_window);
    if (setup.target.display.empty() && setup.colors.canonical_name(setup.target.colorspace) ==
                                            setup.colors.canonical_name(job.plate_colorspace)) {
      holdout.plate_as_read = plate;
      if (plate.has_alpha && !plate.premultiplied) premultiply(*holdout.plate_as_read);
    }
  }
  const bool premultiplied = plate.has_alpha && plate.premultiplied;
  const long replaced = convert_premultiplied(
      plate, premultiplied, setup.colors, job.plate_colorspace, ColorTarget{setup.working, "", ""});
  if (plate.nonfinite_replaced > 0) {
    warnings.push_back(fmt::format("plate '{}': replaced {} NaN/Inf values", plate.path,
                                   plate.nonfinite_replaced));
  }
  warn_nonfinite(warnings, replaced, fmt::format("plate '{}'", plate.path), job.plate_colorspace,
                 setup.working);
  if (plate.has_alpha && !plate.premultiplied) premultiply(plate);
  return plate;
}

// The water of a frame: its AOVs (with wetness) blended over the trail history before it.
struct FrameWater {
  WaterField field;
  io::AovHeader header;
  int frames = 0;                            // AOV frames blended
  std::shared_ptr<const PaneMotion> motion;  // with --shutter or the motion layers
  std::shared_ptr<const PaneIds> ids;        // with the Cryptomatte layer
};

bool needs_motion(const CompJob& job) {
  return job.layers.motion || job.shutter > 0;
}

// The current frame's motion planes (and coverage), taken from its AOVs before they are blended.
std::shared_ptr<const PaneMotion> take_motion(field::AovFrame& frame, const io::AovHeader& header) {
  auto m = std::make_shared<PaneMotion>();
  m->width = frame.width;
  m->height = frame.height;
  m->pane_width_m = header.pane_width_m;
  m->pane_height_m = header.pane_height_m;
  m->forward_u = std::move(frame.plane(field::AovChannel::ForwardU));
  m->forward_v = std::move(frame.plane(field::AovChannel::ForwardV));
  m->backward_u = std::move(frame.plane(field::AovChannel::BackwardU));
  m->backward_v = std::move(frame.plane(field::AovChannel::BackwardV));
  m->coverage = frame.plane(field::AovChannel::Mask);
  return m;
}

// The current frame's drop ids and coverage, taken from its AOVs before they are blended.
std::shared_ptr<const PaneIds> take_ids(field::AovFrame& frame, const io::AovHeader& header) {
  auto ids = std::make_shared<PaneIds>();
  ids->width = frame.width;
  ids->height = frame.height;
  ids->pane_width_m = header.pane_width_m;
  ids->pane_height_m = header.pane_height_m;
  ids->ids = std::move(frame.plane(field::AovChannel::DropId));
  ids->coverage = frame.plane(field::AovChannel::Mask);
  return ids;
}

// The AOV header's pane against what the job says of it.
void check_aov_header(const CompJob& job, const io::AovHeader& header, const std::string& path) {
  if (job.drops_side && sim::parse_drops_side(*job.drops_side) != header.drops_side) {
    throw ValueError(fmt::format("--drops-side {} differs from '{}' (rivulet/dropsSide = {})",
                                 *job.drops_side, path, sim::drops_side_name(header.drops_side)));
  }
  if (job.glass_thickness_mm &&
      std::abs(*job.glass_thickness_mm * 1e-3 - header.glass_thickness_m) > 1e-9) {
    throw ValueError(
        fmt::format("--glass-thickness-mm {} differs from '{}' (rivulet/glassThickness = {} mm)",
                    *job.glass_thickness_mm, path, header.glass_thickness_m * 1e3));
  }
}

// The AOV images of a frame's water: its trail history, oldest first, then the frame itself
// (with wetness, and the motion and id channels the job needs).
std::vector<io::AovImage> read_frame_aovs(const CompJob& job, const CompPlan& plan,
                                          const core::FramePattern& aov, int frame) {
  static const std::vector<field::AovChannel> kShadeChannels = {
      field::AovChannel::Mask, field::AovChannel::Thickness, field::AovChannel::NormalX,
      field::AovChannel::NormalY, field::AovChannel::NormalZ};
  std::vector<io::AovImage> aovs;
  for (int h : trail_frames(frame, job.trails, plan.aov_frames)) {
    std::vector<field::AovChannel> channels = kShadeChannels;
    if (h == frame) channels.push_back(field::AovChannel::Wetness);
    if (h == frame && needs_motion(job)) {
      channels.insert(channels.end(), {field::AovChannel::ForwardU, field::AovChannel::ForwardV,
                                       field::AovChannel::BackwardU, field::AovChannel::BackwardV});
    }
    if (h == frame && job.layers.cryptomatte) channels.push_back(field::AovChannel::DropId);
    aovs.push_back(io::read_aov_exr(aov.expand(h), channels));
  }
  return aovs;
}

// The AOVs of each frame, read beside other work (OpenEXR inflates them on its own threads): the
// first frame's beside the set-up and the first plate, the next frame's while this one is shaded
// and written. A pending read is waited for by its future's destructor on every way out.
class AovPrefetch {
 public:
  AovPrefetch(const CompJob& job, const CompPlan& plan)
      : job_(job), plan_(plan), aov_(core::FramePattern::parse(job.aov)) {}
  /// Starts reading the AOVs of frames[index] (nothing past the last frame).
  void start(std::size_t index) {
    if (index < plan_.frames.size()) {
      pending_ = std::async(std::launch::async, [this, frame = plan_.frames[index]] {
        return read_frame_aovs(job_, plan_, aov_, frame);
      });
    }
  }
  /// The AOVs started last.
  std::vector<io::AovImage> take() { return pending_.get(); }

 private:
  const CompJob& job_;
  const CompPlan& plan_;
  core::FramePattern aov_;
  std::future<std::vector<io::AovImage>> pending_;
};

// The water of `frame` from its AOVs (read_frame_aovs), checked against the run so far.
FrameWater read_water(const CompJob& job, const CompPlan& plan, const JobSetup& setup, int frame,
                      std::vector<io::AovImage> aovs, RunConsistency& consistency) {
  const std::vector<int> history = trail_frames(frame, job.trails, plan.aov_frames);
  for (std::size_t i = 0; i < aovs.size(); ++i) {
    consistency.check_aov(aovs[i].header, setup.aov.expand(history[i]));
  }
  FrameWater water;
  water.header = aovs.back().header;
  check_aov_header(job, water.header, setup.aov.expand(frame));
  if (needs_motion(job)) water.motion = take_motion(aovs.back().frame, water.header);
  if (job.layers.cryptomatte) water.ids = take_ids(aovs.back().frame, water.header);
  std::vector<const field::AovFrame*> earlier;
  for (std::size_t i = 0; i + 1 < aovs.size(); ++i) earlier.push_back(&aovs[i].frame);
  water.field = blend_water(std::move(aovs.back().frame), earlier, job.trails,
                            water.header.pane_width_m, water.header.pane_height_m);
  water.frames = static_cast<int>(aovs.size());
  return water;
}

GlassSpec glass_of(const io::AovHeader& header) {
  GlassSpec glass;
  glass.pane_width_m = header.pane_width_m;
  glass.pane_height_m = header.pane_height_m;
  glass.thickness_m = header.glass_thickness_m;
  glass.side = header.drops_side;
  return glass;
}

// How the camera sees the pane in one frame and what a ray through the drops meets: the pane's
// geometry (with a corner pin, traced in a frame the pane fills, as wide as the plate, and
// mapped onto the plate), the scene depth (the plate's depth channel, which must outlive this),
// and the DropOptics of the job's mode. Built in place (the optics refer to the geometry).
class FrameOptics {
 public:
  FrameOptics(const CompJob& job, const CompPlan& plan, int frame, const io::Plate& plate,
              const FrameWater& water, const FrameDroplets& droplets)
      : glass_(glass_of(water.header)),
        width_(static_cast<int>(plate.display_window.width())),
        height_(plan.corner_pin ? pane_filled_height(width_, glass_)
                                : static_cast<int>(plate.display_window.height())),
        pin_(plan.corner_pin ? std::optional<Homography>(plan.corner_pin->homography(
                                   frame, width_, height_, plate.display_window.height()))
                             : std::nullopt),
        geometry_(width_, height_, glass_, camera_for(job, plate),
                  pin_ ? FitMode::Stretch : job.fit) {
    OpticsSettings settings = job.optics;
    settings.plate_distance_m = job.plate_distance_m;
    if (!job.plate_depth.empty()) {
      const io::PixelBox disp = plate.display_window;
      settings.depth = [&plate, disp, fallback_m = job.plate_distance_m](double px, double py) {
        return depth_at(plate, static_cast<int>(std::floor(px)) + disp.min_x,
                        static_cast<int>(std::floor(py)) + disp.min_y, fallback_m);
      };
    }
    const OpticsContext context{geometry_, water.field, settings};
    if (job.mode == CompMode::Raytrace) {
      const double face = drops_face_z(water.header);
      mesh_ = droplets.mesh && droplets.face_z == face
                  ? droplets.mesh
                  : std::make_shared<DropletMesh>(*droplets.grid, face);
      drop_optics_ = std::make_unique<RaytraceOptics>(context, mesh_, job.max_bounces);
    } else {
      drop_optics_ = make_drop_optics(job.mode, context);
    }
    if (pin_) pinned_ = std::make_unique<PinnedOptics>(*drop_optics_, *pin_);
  }
  FrameOptics(const FrameOptics&) = delete;
  FrameOptics& operator=(const FrameOptics&) = delete;

  const PaneGeometry& geometry() const { return geometry_; }
  const DropOptics& optics() const { return pinned_ ? *pinned_ : *drop_optics_; }
  const Homography* pin() const { return pin_ ? &*pin_ : nullptr; }
  std::size_t triangles() const { return mesh_ ? mesh_->triangle_count() : 0; }

 private:
  // The height of a frame `width` pixels wide that the pane fills.
  static int pane_filled_height(int width, const GlassSpec& glass) {
    return std::max(
        1, static_cast<int>(std::lround(width * glass.pane_height_m / glass.pane_width_m)));
  }

  GlassSpec glass_;
  int width_, height_;
  std::optional<Homography> pin_;
  PaneGeometry geometry_;
  std::shared_ptr<DropletMesh> mesh_;
  std::unique_ptr<DropOptics> drop_optics_;
  std::unique_ptr<PinnedOptics> pinned_;
};

// The output's compression: the job's, else the plate's (when lossless or with no data layers),
// else -1 (the writer's ZIP).
int output_compression(const CompJob& job, const io::Plate& plate) {
  if (!job.compression.empty()) return io::parse_exr_compression(job.compression, "--compression");
  if (plate.exr_compression >= 0 &&
      !(io::exr_compression_is_lossy(plate.exr_compression) && writes_data_layers(job))) {
    return plate.exr_compression;
  }
  return -1;
}

// The comp in the output space, with the plate's metadata (its chromaticities only when the
// output is in the plate's space; else those of the output space, when it has them), the output
// colour space and the command line.
void write_frame(const CompJob& job, const JobSetup& setup, const io::Plate& plate,
                 const FrameHoldout& holdout, CompResult& result, const PlateCryptomatte* crypto,
                 const std::string& path, std::vector<std::string>& warnings) {
  const color::ColorSystem& colors = setup.colors;
  const ColorTarget& target = setup.target;
  const std::string out_space = target.display.empty() ? colors.canonical_name(target.colorspace)
                                                       : target.display + " / " + target.view;
  long replaced = convert_premultiplied(result.beauty, true, colors, setup.working, target);
  if (job.layers.drops) {
    replaced += convert_premultiplied(result.drops, true, colors, setup.working, target);
  }
  if (job.layers.trails) {
    replaced += convert_premultiplied(result.trails, true, colors, setup.working, target);
  }
  warn_nonfinite(warnings, replaced, "the comp", setup.working, out_space);
  if (holdout.plate_as_read)
    restore_held_plate(result.beauty, *holdout.plate_as_read, *holdout.matte);
  io::ExrMetadata metadata;
  metadata.carried_from = &plate;
  metadata.carry_chromaticities =
      target.display.empty() &&
      colors.canonical_name(target.colorspace) == colors.canonical_name(job.plate_colorspace);
  if (target.display.empty() && !(metadata.carry_chromaticities && plate.chromaticities)) {
    if (const auto xy = color::native_chromaticities(colors, target.colorspace)) {
      metadata.chromaticities = io::PlateChromaticities{
          float(xy->red[0]),  float(xy->red[1]),  float(xy->green[0]), float(xy->green[1]),
          float(xy->blue[0]), float(xy->blue[1]), float(xy->white[0]), float(xy->white[1])};
    }
  }
  metadata.strings = {{"oiio:ColorSpace", out_space},
                      {"rivulet/colorspace", out_space},
                      {"rivulet/commandLine", job.command_line},
                      {"rivulet/version", version()}};
  if (crypto) {
    for (auto& kv : cryptomatte_metadata(crypto->drop_ids)) metadata.strings.push_back(kv);
  }
  io::CompExrOptions exr;
  exr.alpha = plate.has_alpha;
  exr.half = job.out_half;
  exr.compression = output_compression(job, plate);
  io::write_comp_exr(
      path,
      {&result.beauty, job.layers.drops ? &result.drops : nullptr,
       job.layers.trails ? &result.trails : nullptr, job.layers.stmap ? &result.stmap : nullptr,
       job.layers.motion ? &result.motion : nullptr, crypto ? &crypto->pairs : nullptr,
       PlateCryptomatte::kFloats, kCryptoLayer},
      metadata, exr);
}

// Renders frames[index]: plate, water, optics, shading, output, each step timed.
CompFrameReport render_frame(const CompJob& job, const CompPlan& plan, const JobSetup& setup,
                             DropletsPrefetch& droplets, AovPrefetch& aovs, std::size_t index,
                             RunConsistency& consistency) {
  const int frame = plan.frames[index];
  CompFrameReport report;
  report.frame = frame;
  report.output = setup.out.expand(frame);
  with_context(fmt::format("frame {}", frame), [&] {
    auto clock = std::chrono::steady_clock::now();
    FrameHoldout holdout;
    const io::Plate plate = read_working_plate(job, setup, frame, report.warnings, holdout);
    consistency.check_plate(plate);
    report.plate_s = seconds_since(clock);
    const FrameWater water = read_water(job, plan, setup, frame, aovs.take(), consistency);
    aovs.start(index + 1);
    report.trail_frames = water.frames;
    report.water_s = seconds_since(clock);
    const FrameDroplets droplet_set = droplets.take();
    if (const openvdb::FloatGrid::Ptr& droplet_grid = droplet_set.grid) {
      const auto hash = (*droplet_grid)[io::kAttrConfigHash];
      consistency.check_vdb(hash ? hash->str() : "",
                            core::FramePattern::parse(job.vdb).expand(frame));
    }
    const FrameOptics optics(job, plan, frame, plate, water, droplet_set);
    report.triangles = optics.triangles();
    report.optics_s = seconds_since(clock);
    LookSettings look = setup.look;
    look.focus_m = optics.geometry().camera().focus_m.value_or(job.plate_distance_m);
    look.shutter = job.shutter;
    look.plate_distance_m = job.plate_distance_m;
    look.motion = water.motion;
    CompResult result = composite_frame(plate, water.field, optics.geometry(), optics.optics(),
                                        look, job.layers, optics.pin());
    if (holdout.matte) {
      std::vector<std::pair<std::vector<float>*, int>> extra;
      if (job.layers.motion) extra.push_back({&result.motion, PlateMotion::kFloats});
      apply_holdout(result, plate, *holdout.matte, extra);
    }
    std::optional<PlateCryptomatte> crypto;
    if (water.ids) {
      crypto = plate_cryptomatte(*water.ids, optics.geometry(), plate.display_window,
                                 result.beauty.data_window, optics.pin());
      if (holdout.matte) hold_out_cryptomatte(*crypto, *holdout.matte);
    }
    report.wet_pixels = result.wet_pixels;
    report.coc_px = result.coc_px;
    report.shade_s = seconds_since(clock);
    droplets.start(index + 1);
    write_frame(job, setup, plate, holdout, result, crypto ? &*crypto : nullptr, report.output,
                report.warnings);
    report.write_s = seconds_since(clock);
  });
  return report;
}

}  // namespace

std::vector<CompFrameReport> run_comp_job(
    const CompJob& job, const std::function<void(const CompFrameReport&)>& on_frame) {
  const CompPlan plan = plan_comp_job(job);
  DropletsPrefetch droplets(job, plan);
  droplets.start(0);
  AovPrefetch aovs(job, plan);
  aovs.start(0);
  const JobSetup setup(job, plan);
  std::vector<CompFrameReport> reports;
  RunConsistency consistency;
  for (std::size_t index = 0; index < plan.frames.size(); ++index) {
    reports.push_back(render_frame(job, plan, setup, droplets, aovs, index, consistency));
    if (on_frame) on_frame(reports.back());
  }
  return reports;
}

}  // namespace rivulet::comp
