// rivulet.comp (docs/python.md "Compositing"): `rivulet comp` as a function, its options as
// keyword arguments (a list where the CLI takes a comma list), through comp::run_comp_job, so a
// frame or a range renders exactly as the CLI renders it. The frames render with the GIL
// released; progress and Ctrl-C between frames (long_call.h).
#include <array>
#include <optional>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "bindings.h"
#include "long_call.h"
#include "rivulet/comp/comp_job.h"
#include "rivulet/comp/layer_names.h"
#include "rivulet/core/error.h"

namespace py = pybind11;

namespace rivulet::python {
namespace {

using OptDouble = std::optional<double>;
using OptString = std::optional<std::string>;

void check_range(const char* name, double value, double lo, double hi) {
  if (!(value >= lo && value <= hi))
    throw UsageError(fmt::format("{} = {} is out of range [{}, {}]", name, value, lo, hi));
}

void check_positive(const char* name, const OptDouble& value) {
  if (value && !(*value > 0))
    throw UsageError(fmt::format("{} = {} must be a positive number", name, *value));
}

// A frame list: an int, or oiiotool's grammar as text.
std::string frames_text(const py::object& frames) {
  if (frames.is_none()) return "";
  if (py::isinstance<py::int_>(frames)) return std::to_string(frames.cast<long long>());
  return frames.cast<std::string>();
}

py::dict report_dict(const comp::CompFrameReport& r) {
  py::dict seconds;
  seconds["plate"] = r.plate_s;
  seconds["water"] = r.water_s;
  seconds["optics"] = r.optics_s;
  seconds["shade"] = r.shade_s;
  seconds["write"] = r.write_s;
  py::dict d;
  d["frame"] = r.frame;
  d["output"] = r.output;
  d["wet_pixels"] = r.wet_pixels;
  d["coc_px"] = r.coc_px;
  d["trail_frames"] = r.trail_frames;
  d["triangles"] = r.triangles;
  d["seconds"] = seconds;
  return d;
}

// Everything the CLI's option checks hold, for the values that reach the job unchecked.
void check_job(const comp::CompJob& job, const py::kwargs& extra) {
  if (!extra.empty()) {
    std::vector<std::string> names;
    for (const auto& item : extra) names.push_back(py::str(item.first));
    throw UsageError(fmt::format("comp: unknown keyword argument(s) {}", fmt::join(names, ", ")));
  }
  if (job.missing_frames != "error" && job.missing_frames != "black" &&
      job.missing_frames != "hold")
    throw UsageError(
        fmt::format("missing_frames '{}': expected error, black or hold", job.missing_frames));
  if (!(job.plate_distance_m > 0))
    throw UsageError(
        fmt::format("plate_distance_m = {} must be a positive number", job.plate_distance_m));
  check_range("trails", job.trails.frames, 1, 1000);
  check_range("trail_alpha", job.trails.alpha, 0, 1);
  check_range("fog", job.look.fog, 0, 1);
  check_range("film_blur_px", job.look.film_blur_px, 0, 1e300);
  check_range("film_distort_px", job.look.film_distort_px, 0, 1e300);
  check_range("highlight", job.look.highlight_intensity, 0, 1e300);
  check_range("max_bounces", job.max_bounces, 1, 64);
  check_positive("focal_mm", job.focal_mm);
  check_positive("filmback_mm", job.filmback_mm);
  check_positive("fstop", job.fstop);
  check_positive("focus_m", job.focus_m);
  check_positive("glass_thickness_mm", job.glass_thickness_mm);
  if (job.drops_side && *job.drops_side != "far" && *job.drops_side != "near")
    throw UsageError(fmt::format("drops_side '{}': expected far or near", *job.drops_side));
  if (job.look.tint)
    for (float v : *job.look.tint) check_range("tint", v, 0, 1);
}

}  // namespace

void bind_comp(py::module_& m) {
  m.def(
      "comp",
      [](const std::string& plate, const std::string& plate_colorspace, const std::string& aov,
         const std::string& out, const py::object& frames, const std::string& mode,
         const std::string& vdb, const std::string& out_colorspace, const std::string& display,
         const std::string& view, const OptString& ocio, const std::vector<std::string>& layers,
         int trails, double trail_alpha, const OptDouble& focal_mm, const OptDouble& filmback_mm,
         const OptDouble& fstop, const OptDouble& focus_m, const OptString& fit,
         const std::string& corner_pin, const std::string& env, const std::string& env_colorspace,
         const OptString& drops_side, const OptDouble& glass_thickness_mm,
         const std::optional<std::array<float, 3>>& tint, double fog, double film_blur_px,
         double film_distort_px, double highlight, int max_bounces, bool out_float, bool no_clobber,
         const std::string& plate_layer, const std::string& plate_view,
         const std::string& missing_frames, const std::string& plate_depth, double plate_distance_m,
         const std::string& command_line, const py::object& progress, const py::kwargs& extra) {
        comp::CompJob job;
        job.plate = plate;
        job.plate_colorspace = plate_colorspace;
        job.aov = aov;
        job.out = out;
        job.frames = frames_text(frames);
        job.mode = comp::parse_comp_mode(mode);
        job.vdb = vdb;
        job.out_color.colorspace = out_colorspace;
        job.out_color.display = display;
        job.out_color.view = view;
        job.ocio = ocio;
        job.layers = comp::parse_layer_names(layers, "layers");
        job.trails.frames = trails;
        job.trails.alpha = trail_alpha;
        job.focal_mm = focal_mm;
        job.filmback_mm = filmback_mm;
        job.fstop = fstop;
        job.focus_m = focus_m;
        if (fit) job.fit = comp::parse_fit_mode(*fit);
        job.corner_pin = corner_pin;
        job.env = env;
        job.env_colorspace = env_colorspace;
        job.drops_side = drops_side;
        job.glass_thickness_mm = glass_thickness_mm;
        job.look.tint = tint;
        job.look.fog = fog;
        job.look.film_blur_px = film_blur_px;
        job.look.film_distort_px = film_distort_px;
        job.look.highlight_intensity = highlight;
        job.max_bounces = max_bounces;
        job.out_half = !out_float;
        job.no_clobber = no_clobber;
        job.plate_layer = plate_layer;
        job.plate_view = plate_view;
        job.missing_frames = missing_frames;
        job.plate_depth = plate_depth;
        job.plate_distance_m = plate_distance_m;
        job.command_line = command_line;
        check_job(job, extra);

        LongCall call(progress, 0);
        std::vector<comp::CompFrameReport> reports;
        {
          py::gil_scoped_release nogil;
          call.set_total(static_cast<int>(comp::plan_comp_job(job).frames.size()));
          reports = comp::run_comp_job(
              job, [&call](const comp::CompFrameReport& r) { call.step(r.frame); });
        }
        py::list result;
        for (const comp::CompFrameReport& r : reports) result.append(report_dict(r));
        return result;
      },
      py::arg("plate"), py::arg("plate_colorspace"), py::arg("aov"), py::arg("out"), py::kw_only(),
      py::arg("frames") = py::none(), py::arg("mode") = "refract", py::arg("vdb") = "",
      py::arg("out_colorspace") = "", py::arg("display") = "", py::arg("view") = "",
      py::arg("ocio") = py::none(), py::arg("layers") = std::vector<std::string>{},
      py::arg("trails") = 1, py::arg("trail_alpha") = 0.07, py::arg("focal_mm") = py::none(),
      py::arg("filmback_mm") = py::none(), py::arg("fstop") = py::none(),
      py::arg("focus_m") = py::none(), py::arg("fit") = py::none(), py::arg("corner_pin") = "",
      py::arg("env") = "", py::arg("env_colorspace") = "", py::arg("drops_side") = py::none(),
      py::arg("glass_thickness_mm") = py::none(), py::arg("tint") = py::none(),
      py::arg("fog") = 0.0, py::arg("film_blur_px") = 6.0, py::arg("film_distort_px") = 2.0,
      py::arg("highlight") = 4.0, py::arg("max_bounces") = 8, py::arg("float") = false,
      py::arg("no_clobber") = false, py::arg("plate_layer") = "", py::arg("plate_view") = "",
      py::arg("missing_frames") = "error", py::arg("plate_depth") = "",
      py::arg("plate_distance_m") = 10.0, py::arg("command_line") = "rivulet (Python)",
      py::arg("progress") = py::none(),
      "Composites the drops of the AOV sequence `aov` over the plate `plate` into `out`, as "
      "`rivulet comp` does; each keyword is the CLI option of the same name ('-' as '_'; "
      "layers a list, tint an (r, g, b) tuple, float for --float). `frames`: an int or a frame "
      "list ('1-48x2'); default the AOVs' frames on disk. Returns one dict per frame written "
      "(the --json summary's 'frames'). `progress`: progress(done, total, frame).");
}

}  // namespace rivulet::python
