// `rivulet comp`: composite the sim's drops over a live-action plate (DESIGN.md
// "Compositing"). Options here; the work is comp::run_comp_job.
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "cli/command.h"
#include "cli/number_checks.h"
#include "rivulet/comp/comp_job.h"
#include "rivulet/comp/layer_names.h"
#include "rivulet/core/error.h"
#include "rivulet/core/progress.h"

namespace rivulet::cli {
namespace {

struct CompCliOptions {
  comp::CompJob job;
  std::string mode = "refract";
  std::string fit;
  std::string layers;
  std::string tint;
  std::optional<double> focal_mm, filmback_mm, fstop, focus_m, glass_thickness_mm;
  std::optional<std::string> drops_side;
  std::string ocio;
  bool out_float = false;
};

std::array<float, 3> parse_rgb(const std::string& text, const char* option) {
  std::array<float, 3> rgb{};
  std::istringstream in(text);
  std::string part;
  int n = 0;
  while (std::getline(in, part, ',')) {
    try {
      if (n < 3) rgb[static_cast<std::size_t>(n)] = std::stof(part);
    } catch (const std::exception&) {
      throw UsageError(fmt::format("{} '{}': '{}' is not a number", option, text, part));
    }
    ++n;
  }
  if (n == 1) rgb[1] = rgb[2] = rgb[0];
  if (n != 1 && n != 3) {
    throw UsageError(fmt::format("{} '{}': expected R,G,B (or one value)", option, text));
  }
  for (float v : rgb) {
    if (!(v >= 0 && v <= 1)) {
      throw UsageError(fmt::format("{} '{}': each value must be in 0..1", option, text));
    }
  }
  return rgb;
}

comp::LayerSet parse_layers(const std::string& text) {
  std::vector<std::string> names;
  std::istringstream in(text);
  std::string name;
  while (std::getline(in, name, ',')) names.push_back(name);
  return comp::parse_layer_names(names, "--layers");
}

void run(CompCliOptions& o, const CommonOptions& common) {
  comp::CompJob& job = o.job;
  job.mode = comp::parse_comp_mode(o.mode);
  if (!o.fit.empty()) job.fit = comp::parse_fit_mode(o.fit);
  job.layers = parse_layers(o.layers);
  if (!o.tint.empty()) job.look.tint = parse_rgb(o.tint, "--tint");
  job.focal_mm = o.focal_mm;
  job.filmback_mm = o.filmback_mm;
  job.fstop = o.fstop;
  job.focus_m = o.focus_m;
  job.glass_thickness_mm = o.glass_thickness_mm;
  job.drops_side = o.drops_side;
  if (!o.ocio.empty()) job.ocio = o.ocio;
  job.out_half = !o.out_float;
  job.command_line = common.command_line;
  job.json = common.json_path;
  const comp::CompPlan plan = comp::plan_comp_job(job);
  core::Progress progress("frame", static_cast<int>(plan.frames.size()), common.quiet);
  progress.set_command("comp");
  nlohmann::json frames = nlohmann::json::array();
  const auto reports = comp::run_comp_job(job, [&](const comp::CompFrameReport& r) {
    for (const std::string& w : r.warnings) {
      if (!common.quiet) std::cerr << "rivulet WARNING: frame " << r.frame << ": " << w << "\n";
    }
    if (common.verbosity > 0) {
      progress.note(
          fmt::format("frame {}: plate {:.2f} s, water {:.2f} s, optics {:.2f} s, shade "
                      "{:.2f} s, write {:.2f} s; {} wet pixels, {} trail frames",
                      r.frame, r.plate_s, r.water_s, r.optics_s, r.shade_s, r.write_s, r.wet_pixels,
                      r.trail_frames));
    }
    progress.frame_done(r.frame, r.output,
                        r.plate_s + r.water_s + r.optics_s + r.shade_s + r.write_s);
    frames.push_back({{"frame", r.frame},
                      {"output", r.output},
                      {"wet_pixels", r.wet_pixels},
                      {"coc_px", r.coc_px},
                      {"trail_frames", r.trail_frames},
                      {"triangles", r.triangles},
                      {"warnings", r.warnings},
                      {"seconds",
                       {{"plate", r.plate_s},
                        {"water", r.water_s},
                        {"optics", r.optics_s},
                        {"shade", r.shade_s},
                        {"write", r.write_s}}}});
  });
  progress.finish();
  write_json_summary(
      common,
      {{"command", "comp"}, {"mode", o.mode}, {"frames", frames}, {"frame_count", reports.size()}});
}

void setup_comp(CLI::App& app, CommonOptions& common) {
  auto o = std::make_shared<CompCliOptions>();
  comp::CompJob& job = o->job;
  CLI::App* cmd = app.add_subcommand(
      "comp",
      "Composite the drops over a plate: distort, refract or ray trace it through the "
      "water of the AOVs, with film, fog, trails and layers");
  cmd->add_option("--plate", job.plate, "Plate sequence (plate.####.exr; # is one digit)")
      ->required();
  cmd->add_option("--plate-colorspace", job.plate_colorspace, "Colour space of the plate")
      ->required();
  cmd->add_option("--plate-layer", job.plate_layer, "Layer of the plate to read (default RGBA)");
  cmd->add_option("--plate-view", job.plate_view, "View of a stereo plate (e.g. left)");
  cmd->add_option("--missing-frames", job.missing_frames,
                  "A missing plate frame: error | black | hold (the nearest earlier frame)")
      ->capture_default_str()
      ->check(CLI::IsMember({"error", "black", "hold"}));
  cmd->add_option("--plate-depth", job.plate_depth,
                  "Plate channel with the scene depth in metres (e.g. Z)");
  cmd->add_option("--plate-distance-m", job.plate_distance_m,
                  "Distance of the scene behind the glass")
      ->capture_default_str()
      ->check(positive_number());
  cmd->add_option("--aov", job.aov, "AOV sequence of `rivulet sim --aov`")->required();
  cmd->add_option("--vdb", job.vdb, "VDB sequence of `rivulet sim --vdb` (for raytrace)");
  cmd->add_option("--mode", o->mode, "distort | refract | raytrace")
      ->capture_default_str()
      ->check(CLI::IsMember({"distort", "refract", "raytrace"}));
  cmd->add_option("--out", job.out, "Output sequence (wet.####.exr)")->required();
  cmd->add_option("--out-colorspace", job.out_color.colorspace,
                  "Colour space of the output (default: the working space)");
  cmd->add_option("--display", job.out_color.display, "OCIO display for a review render");
  cmd->add_option("--view", job.out_color.view, "OCIO view (with --display)");
  cmd->add_option("--ocio", o->ocio, "OCIO config (default: $OCIO, then the project's)");
  cmd->add_option("--frames", job.frames,
                  "Frames in oiiotool's grammar (1-48, 1-10x2); default: the AOVs' frames");
  cmd->add_option("--layers", o->layers,
                  "Extra layers: drops,trails,stmap,motion (forward and backward, plate pixels),"
                  "cryptomatte (per-drop ids, CryptoDrops)");
  cmd->add_option("--shutter", job.shutter,
                  "Motion-blur the drops over this shutter interval in frames, centred on the "
                  "frame (0.5: 180 degrees; default 0, none)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 4.0));
  cmd->add_option("--trails", job.trails.frames,
                  "Frame-blended trails, a stylised effect (thesis 13.5): frames blended, this one "
                  "included (default 1: off; the film on the glass is always rendered)")
      ->capture_default_str()
      ->check(CLI::Range(1, 1000));
  cmd->add_option("--trail-alpha", job.trails.alpha, "Blending factor of the trails")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1.0));
  cmd->add_option("--focal-mm", o->focal_mm, "Focal length (default: plate metadata, else 35)")
      ->check(positive_number());
  cmd->add_option("--filmback-mm", o->filmback_mm,
                  "Film back width (default: plate metadata, else 36)")
      ->check(positive_number());
  cmd->add_option("--fstop", o->fstop, "f-number: defocus the drops (default: no defocus)")
      ->check(positive_number());
  cmd->add_option("--focus-m", o->focus_m,
                  "Focus distance (default: plate metadata, else the plate distance)")
      ->check(positive_number());
  cmd->add_option("--fit", o->fit, "Fit a pane of another aspect: width | height | stretch")
      ->check(CLI::IsMember({"width", "height", "stretch"}));
  cmd->add_option("--corner-pin", job.corner_pin,
                  "Tracked window: per frame, corners BL BR TR TL in pixels (docs/comp.md)");
  cmd->add_option("--holdout", job.holdout,
                  "Matte sequence (matte.####.exr): where its alpha (else its first channel) is "
                  "1 there are no drops, the comp is the plate");
  cmd->add_option("--env", job.env,
                  "Lat-long image the water reflects (default: uniform dark grey)");
  cmd->add_option("--env-colorspace", job.env_colorspace,
                  "Colour space of --env (default: the working space)");
  cmd->add_option("--drops-side", o->drops_side,
                  "far | near; must match the AOVs (rivulet/dropsSide)")
      ->check(CLI::IsMember({"far", "near"}));
  cmd->add_option("--glass-thickness-mm", o->glass_thickness_mm,
                  "Must match the AOVs (rivulet/glassThickness)")
      ->check(positive_number());
  cmd->add_option("--tint", o->tint, "Drop colour, transmission per mm of water: R,G,B in 0..1");
  cmd->add_option("--fog", job.look.fog, "Condensation density 0..1, cleared by the water")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1.0));
  cmd->add_option("--film-strength", job.look.film_strength,
                  "Scale of the water film's refraction and scatter (1: physical; 0: none)")
      ->capture_default_str()
      ->check(non_negative_number());
  cmd->add_option("--film-blur-px", job.look.film_blur_px, "Blur of fully wet film")
      ->capture_default_str()
      ->check(non_negative_number());
  cmd->add_option("--film-distort-px", job.look.film_distort_px,
                  "fBm ripple of fully wet film, on top of its refraction")
      ->capture_default_str()
      ->check(non_negative_number());
  cmd->add_option("--highlight", job.look.highlight_intensity,
                  "Intensity of the light in specular highlights")
      ->capture_default_str()
      ->check(non_negative_number());
  cmd->add_option("--max-bounces", job.max_bounces, "Ray bounces in raytrace mode")
      ->capture_default_str()
      ->check(CLI::Range(1, 64));
  cmd->add_flag("--float", o->out_float, "Write float colour channels (default half)");
  cmd->add_option("--compression", job.compression,
                  "EXR compression: none rle zips zip piz pxr24 b44 b44a dwaa dwab (default: "
                  "the plate's; zip for a lossy plate's with data layers)");
  cmd->add_flag("--no-clobber", job.no_clobber, "Refuse to overwrite existing outputs");
  cmd->callback([o, &common] { run(*o, common); });
}

RIVULET_COMMAND("comp", setup_comp);

}  // namespace
}  // namespace rivulet::cli
