// The effect's parameters: definitions with the CLI's defaults, and reading them back. See
// effect_params.h.
#include "effect_params.h"

#include <cmath>
#include <vector>

#include <fmt/format.h>

#include "host_suites.h"
#include "rivulet/core/error.h"

namespace rivulet::ofx {
namespace {

const OfxParameterSuiteV1& params() {
  return *suites().param;
}

OfxParamSetHandle param_set(OfxImageEffectHandle effect) {
  OfxParamSetHandle set = nullptr;
  check(suites().effect->getParamSet(effect, &set), "getParamSet");
  return set;
}

// Defines one parameter with its label, hint and page; returns its property set.
Props define(OfxParamSetHandle set, const char* type, const char* name, const char* label,
             const char* hint, Props page) {
  OfxPropertySetHandle h = nullptr;
  check(params().paramDefine(set, type, name, &h), name);
  Props p(h);
  p.set(kOfxPropLabel, label);
  p.set(kOfxParamPropHint, hint);
  p.set(kOfxParamPropScriptName, name);
  int children = 0;
  suites().property->propGetDimension(page.handle(), kOfxParamPropPageChild, &children);
  page.set(kOfxParamPropPageChild, name, children);
  return p;
}

void define_double(OfxParamSetHandle set, Props page, const char* name, const char* label,
                   const char* hint, double def, double min, double max, double display_max) {
  Props p = define(set, kOfxParamTypeDouble, name, label, hint, page);
  p.set(kOfxParamPropDefault, def);
  p.set(kOfxParamPropMin, min);
  p.set(kOfxParamPropMax, max);
  p.set(kOfxParamPropDisplayMin, min);
  p.set(kOfxParamPropDisplayMax, display_max);
}

void define_int(OfxParamSetHandle set, Props page, const char* name, const char* label,
                const char* hint, int def, int min, int max) {
  Props p = define(set, kOfxParamTypeInteger, name, label, hint, page);
  p.set(kOfxParamPropDefault, def);
  p.set(kOfxParamPropMin, min);
  p.set(kOfxParamPropMax, max);
  p.set(kOfxParamPropDisplayMin, min);
  p.set(kOfxParamPropDisplayMax, std::min(max, 100));
}

void define_string(OfxParamSetHandle set, Props page, const char* name, const char* label,
                   const char* hint, const char* def, bool file) {
  Props p = define(set, kOfxParamTypeString, name, label, hint, page);
  p.set(kOfxParamPropDefault, def);
  p.set(kOfxParamPropStringMode, file ? kOfxParamStringIsFilePath : kOfxParamStringIsSingleLine);
  if (file) p.set(kOfxParamPropStringFilePathExists, 0);
  p.set(kOfxParamPropAnimates, 0);
}

void define_choice(OfxParamSetHandle set, Props page, const char* name, const char* label,
                   const char* hint, const std::vector<const char*>& options, int def) {
  Props p = define(set, kOfxParamTypeChoice, name, label, hint, page);
  for (std::size_t i = 0; i < options.size(); ++i) {
    p.set(kOfxParamPropChoiceOption, options[i], static_cast<int>(i));
  }
  p.set(kOfxParamPropDefault, def);
  p.set(kOfxParamPropAnimates, 0);
}

Props define_page(OfxParamSetHandle set, const char* name, const char* label) {
  OfxPropertySetHandle h = nullptr;
  check(params().paramDefine(set, kOfxParamTypePage, name, &h), name);
  Props p(h);
  p.set(kOfxPropLabel, label);
  return p;
}

OfxParamHandle handle(OfxParamSetHandle set, const char* name) {
  OfxParamHandle h = nullptr;
  check(params().paramGetHandle(set, name, &h, nullptr), name);
  return h;
}

struct Reader {
  OfxParamSetHandle set;
  OfxTime time;
  double real(const char* name) const {
    double v = 0;
    check(params().paramGetValueAtTime(handle(set, name), time, &v), name);
    return v;
  }
  int integer(const char* name) const {
    int v = 0;
    check(params().paramGetValueAtTime(handle(set, name), time, &v), name);
    return v;
  }
  std::string text(const char* name) const {
    char* v = nullptr;
    check(params().paramGetValueAtTime(handle(set, name), time, &v), name);
    return v ? v : "";
  }
  std::array<double, 3> rgb(const char* name) const {
    std::array<double, 3> v{};
    check(params().paramGetValueAtTime(handle(set, name), time, &v[0], &v[1], &v[2]), name);
    return v;
  }
};

void define_water_page(OfxParamSetHandle set) {
  Props page = define_page(set, "pageWater", "Water");
  define_string(set, page, "aovFiles", "AOV files",
                "AOV sequence of `rivulet sim --aov` (aov.####.exr, one digit a #)", "", true);
  define_string(set, page, "vdbFiles", "VDB files",
                "VDB sequence of `rivulet sim --vdb` (raytrace mode)", "", true);
  define_int(set, page, "frameOffset", "Frame offset",
             "AOV frame = host frame + offset (AOVs numbered from another start)", 0, -1000000,
             1000000);
  define_choice(set, page, "mode", "Mode", "distort | refract | raytrace (needs the VDBs)",
                {"distort", "refract", "raytrace"}, 1);
  define_choice(set, page, "output", "Output",
                "beauty: the plate through the water; drops only: premultiplied drops; STMap: "
                "s, t of the refraction in R, G (Nuke's convention)",
                {"beauty", "drops only", "STMap"}, 0);
  define_choice(set, page, "dropsSide", "Drops side",
                "far | near; must match the AOVs (rivulet/dropsSide)",
                {"from the AOVs", "far", "near"}, 0);
  define_double(set, page, "glassThicknessMm", "Glass thickness (mm)",
                "Must match the AOVs (rivulet/glassThickness); 0: from the AOVs", 0, 0, 1000, 20);
  define_int(set, page, "maxBounces", "Max bounces", "Ray bounces in raytrace mode", 8, 1, 64);
  define_int(set, page, "trails", "Trails",
             "Frames blended into trails, this one included (1: off)", 1, 1, 1000);
  define_double(set, page, "trailAlpha", "Trail alpha", "Blending factor of the trails", 0.07, 0, 1,
                1);
}

void define_look_page(OfxParamSetHandle set) {
  Props page = define_page(set, "pageLook", "Look");
  define_double(set, page, "fog", "Fog", "Condensation density 0..1, cleared by the water", 0, 0, 1,
                1);
  Props tint = define(set, kOfxParamTypeRGB, "tint", "Tint",
                      "Drop colour, transmission per mm of water (1,1,1: none)", page);
  tint.set(kOfxParamPropDefault, 1.0, 0);
  tint.set(kOfxParamPropDefault, 1.0, 1);
  tint.set(kOfxParamPropDefault, 1.0, 2);
  define_double(set, page, "highlight", "Highlight", "Intensity of the light in highlights", 4, 0,
                1000, 20);
  define_double(set, page, "filmBlurPx", "Film blur (px)",
                "Blur of fully wet film, full-resolution pixels", 6, 0, 1000, 50);
  define_double(set, page, "filmDistortPx", "Film distort (px)",
                "Ripple of fully wet film, full-resolution pixels", 2, 0, 1000, 20);
  define_string(set, page, "environment", "Environment",
                "Lat-long image the water reflects (empty: uniform dark grey)", "", true);
  define_string(set, page, "environmentColorspace", "Environment colour space",
                "Colour space of the environment (empty: the working space)", "", false);
}

void define_camera_page(OfxParamSetHandle set) {
  Props page = define_page(set, "pageCamera", "Camera and colour");
  define_double(set, page, "focalMm", "Focal length (mm)", "Lens focal length", 35, 0.1, 10000,
                200);
  define_double(set, page, "filmbackMm", "Film back (mm)", "Film back width", 36, 0.1, 1000, 70);
  define_double(set, page, "fstop", "f-stop", "f-number of the defocus of the drops (0: none)", 0,
                0, 1000, 32);
  define_double(set, page, "focusM", "Focus (m)", "Focus distance (0: the plate distance)", 0, 0,
                1e6, 100);
  define_double(set, page, "plateDistanceM", "Plate distance (m)",
                "Distance of the scene behind the glass", 10, 1e-3, 1e6, 100);
  define_choice(set, page, "fit", "Fit", "Fit a pane of another aspect than the frame",
                {"none", "width", "height", "stretch"}, 0);
  define_string(set, page, "ocioConfig", "OCIO config",
                "OCIO config file (empty: $OCIO, then the project's config)", "", true);
  define_string(set, page, "plateColorspace", "Plate colour space",
                "Colour space of the Source clip (a name, alias or role)", "scene_linear", false);
  define_string(set, page, "outColorspace", "Output colour space",
                "Colour space of the Output clip (empty: the plate's)", "", false);
  define_string(set, page, "outDisplay", "Output display",
                "OCIO display for a review output (with a view; empty: a colour space)", "", false);
  define_string(set, page, "outView", "Output view", "OCIO view (with a display)", "", false);
}

}  // namespace

int EffectParams::aov_frame(double time) const {
  return static_cast<int>(std::lround(time)) + frame_offset;
}

void define_params(OfxImageEffectHandle descriptor) {
  const OfxParamSetHandle set = param_set(descriptor);
  define_water_page(set);
  define_look_page(set);
  define_camera_page(set);
}

EffectParams read_params(OfxImageEffectHandle instance, OfxTime time) {
  const Reader r{param_set(instance), time};
  EffectParams p;
  p.aov = r.text("aovFiles");
  p.vdb = r.text("vdbFiles");
  p.frame_offset = r.integer("frameOffset");
  p.env = r.text("environment");
  p.env_colorspace = r.text("environmentColorspace");
  p.ocio = r.text("ocioConfig");
  p.plate_colorspace = r.text("plateColorspace");
  p.out_colorspace = r.text("outColorspace");
  p.display = r.text("outDisplay");
  p.view = r.text("outView");
  p.output = static_cast<OutputChoice>(r.integer("output"));
  comp::PlateCompSettings& s = p.settings;
  s.mode = static_cast<comp::CompMode>(r.integer("mode"));
  if (const int side = r.integer("dropsSide"); side > 0) {
    s.drops_side = side == 1 ? sim::DropsSide::Far : sim::DropsSide::Near;
  }
  if (const double t = r.real("glassThicknessMm"); t > 0) s.glass_thickness_mm = t;
  s.max_bounces = r.integer("maxBounces");
  s.trails = {r.integer("trails"), r.real("trailAlpha")};
  s.look.fog = r.real("fog");
  const auto tint = r.rgb("tint");
  if (tint[0] != 1 || tint[1] != 1 || tint[2] != 1) {
    for (double v : tint) {
      if (!(v >= 0 && v <= 1)) {
        throw ValueError(fmt::format("Tint ({}, {}, {}): each value must be in 0..1", tint[0],
                                     tint[1], tint[2]));
      }
    }
    s.look.tint = {static_cast<float>(tint[0]), static_cast<float>(tint[1]),
                   static_cast<float>(tint[2])};
  }
  s.look.highlight_intensity = r.real("highlight");
  s.look.film_blur_px = r.real("filmBlurPx");
  s.look.film_distort_px = r.real("filmDistortPx");
  s.camera.focal_mm = r.real("focalMm");
  s.camera.filmback_mm = r.real("filmbackMm");
  if (const double f = r.real("fstop"); f > 0) s.camera.fstop = f;
  if (const double f = r.real("focusM"); f > 0) s.camera.focus_m = f;
  s.optics.plate_distance_m = r.real("plateDistanceM");
  s.look.plate_distance_m = s.optics.plate_distance_m;  // the film refracts onto the same scene
  s.fit = static_cast<comp::FitMode>(r.integer("fit"));
  s.layers.drops = p.output == OutputChoice::drops;
  s.layers.stmap = p.output == OutputChoice::stmap;
  return p;
}

comp::PlateCompSettings scaled_to_render(const comp::PlateCompSettings& full, double scale) {
  comp::PlateCompSettings s = full;
  s.look.film_blur_px *= scale;
  s.look.film_distort_px *= scale;
  s.optics.distort_noise_px *= scale;
  return s;
}

}  // namespace rivulet::ofx
