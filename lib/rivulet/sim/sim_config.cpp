// The config schema of the simulation (DESIGN.md "Simulation model") and its translation to SI
// units.
#include "rivulet/sim/sim_config.h"

#include <cmath>
#include <tuple>
#include <utility>

#include <fmt/format.h>

#include "rivulet/core/error.h"

namespace rivulet::sim {

namespace {

std::string where(const core::Config* source, const std::string& key) {
  if (!source) return "";
  const core::SourceLocation loc = source->location(key);
  return loc.file.empty() ? "" : loc.str() + ": ";
}

[[noreturn]] void fail(const core::Config* source, const std::string& key,
                       const std::string& what) {
  throw ConfigError(where(source, key) + what);
}

core::Schema drop_item_schema() {
  core::Schema item;
  item.number("x_m", 0, -1e3, 1e3, "centre x on the pane (m, required)")
      .number("y_m", 0, -1e3, 1e3, "centre y on the pane (m, required)")
      .number("volume_ul", 1, 1e-6, 1e6, "volume (uL, required)")
      .number("vx_m_s", 0.0, -100, 100, "initial velocity x (m/s)")
      .number("vy_m_s", 0.0, -100, 100, "initial velocity y (m/s)");
  return item;
}

// Keys of rain from a direction, splashes and breath figures (rain_catch.h, splash.h,
// breath_figure.h).
void add_weather_keys(core::Schema& s) {
  s.vec3("pane.velocity_m_s", {0.0, 0.0, 0.0}, -200, 200,
         "pane velocity [x, y, z] in the camera frame (m/s), e.g. a moving car's windshield");
  s.vec3("wind.air_m_s", {0.0, 0.0, 0.0}, -200, 200,
         "air velocity [x, y, z] in the camera frame (m/s): carries rain, drags drops");
  s.number("wind.boundary_factor", 0.5, 0, 1,
           "air speed at drop height over the free stream (wind.air_m_s drag)");
  s.boolean("rain.splash", true, "impacts above Mundo's K = 57.7 splash into satellites");
  s.number("rain.condensation_nucleation", 0.2, 0, 1,
           "share of the condensing water that nucleates new drops (the rest grows drops)");
  s.number("rain.condensation_fog", 0, 0, 1,
           "share of the condensing water laid down as film: fog of drops too small to simulate");
}

void read_weather_keys(const core::ResolvedConfig& c, SimParams& p) {
  p.pane.velocity_m_s = c.vec3("pane.velocity_m_s");
  p.wind.air_m_s = c.vec3("wind.air_m_s");
  p.wind.boundary_factor = c.number("wind.boundary_factor");
  p.rain.splash = c.boolean("rain.splash");
  p.rain.condensation_nucleation = c.number("rain.condensation_nucleation");
  p.rain.condensation_fog = c.number("rain.condensation_fog");
}

}  // namespace

core::Schema sim_schema() {
  core::Schema s;
  s.integer("seed", 7, 0, 9007199254740991LL, "seed of every random draw");
  s.number("time.fps", 24, 1, 1000, "frames per second")
      .integer("time.substeps", 8, 1, 1000, "substeps per frame")
      .integer("time.start_frame", 1, -1000000000LL, 1000000000LL, "first frame of the shot")
      .number("time.preroll_s", 0, 0, 36000, "seconds simulated before the first frame");
  s.number("pane.width_m", 0.5, 0.001, 100, "pane width (m)")
      .number("pane.height_m", 0.5, 0.001, 100, "pane height (m)")
      .number("pane.tilt_deg", 90, 0, 180, "tilt from horizontal; 90 = window, > 90 overhangs")
      .string("pane.drops_side", "far", {"far", "near"}, "which face of the glass is wet")
      .number("pane.glass_thickness_mm", 5, 0, 1000, "glass thickness (mm)");
  s.number("surface.advancing_deg", 45, 1, 179, "advancing contact angle")
      .number("surface.receding_deg", 15, 0, 179, "receding contact angle (<= advancing)")
      .number("surface.aff", 5.0, 0, 1000, "affinity factor: affinity = aff / R (thesis 16.3.1)")
      .number("surface.roughness", 0.0, 0, 1, "kr: tangential force scaled by (1 - kr)")
      .number("surface.cell_mm", 5, 0.1, 10000,
              "coarse grid cell size (mm): patches of surface.heterogeneity")
      .vec2("surface.grid", std::nullopt, 1, 4096, "[cols, rows]: overrides cell_mm")
      .optional_string("surface.affinity_map", "affinity map image (first channel, 8-bit code)")
      .optional_string("surface.run_mask",
                       "run mask image (first channel: 1 drops run, 0 a barrier that stops them)")
      .string("surface.affinity_gradient", "none", {"none", "diagonal", "vertical", "horizontal"},
              "built-in affinity map when no affinity_map is given")
      .vec2("surface.gradient_codes", std::make_pair(40.0, 255.0), 1, 255,
            "[from, to] code values of the gradient (top-left to bottom-right)")
      .number("surface.heterogeneity", 0.1, 0, 1, "per-cell random affinity spread")
      .number("surface.friction_beta", 100, 1, 1000, "contact-line friction beta (Li 2023)")
      .number("surface.dynamic_ratio", 0.8, 0, 1, "kinetic over static hysteresis force")
      .number("surface.film_um", 10, 0, 1000, "film a large drop leaves behind it (Kaneda m_max)")
      .number("surface.film_texel_mm", 0.5, 0.05, 0.5, "texel of the fine water film (mm)")
      .number("surface.film_bead_um", 2, 0, 1000,
              "film thinner than this over a tile beads up into a drop (um)")
      .number("surface.shape_noise", 0.1, 0, 0.5, "irregularity of a resting drop's outline")
      .number("surface.shape_pinning", 0.5, 0, 1,
              "share of the hysteresis band that keeps a resting drop's shape")
      .number("surface.merge_blend", 0.6, 0, 3,
              "smooth-union width of close drops, over the smaller's radius (thesis 17.3)")
      .number("surface.trail_min_ul", 0.05, 0, 1000, "Kaneda m_min (uL)")
      .number("surface.trail_w2", 0.1, 0.001, 1, "Kaneda w2")
      .number("surface.meander", 0.3, 0, 5, "meander steering force over downhill weight")
      .number("surface.max_radius_mm", 0, 0, 1000,
              "art-direction cap: a running drop past this base radius splits; 0: none")
      .number("surface.bead_fraction", 0.03, 0, 0.5,
              "volume fraction a pearling drop sheds per pearl");
  s.animated("rain.rate_mm_h", 0, 0, 1000, "rainfall through a horizontal surface (mm/h)")
      .optional_string("rain.emit_mask", "emit mask image (first channel 0..1)")
      .string("rain.start", "none", {"none", "scatter", "row"}, "start state (thesis 16.3)")
      .integer("rain.start_count", 100, 0, 10000000, "drops of the start state")
      .vec2("rain.start_volume_ul", std::make_pair(2.0, 10.0), 1e-4, 1e6,
            "[min, max] volume of start-state drops (uL)")
      .number("rain.min_diameter_mm", 0.2, 0.01, 10, "smallest raindrop drawn (mm)")
      .number("rain.max_diameter_mm", 6, 0.01, 10, "largest raindrop drawn (mm)")
      .number("rain.condensation_mm_h", 0, 0, 1000, "water condensing on the glass (mm/h)")
      .number("rain.condensation_volume_ul", 0.02, 1e-5, 100, "condensation nucleus volume (uL)");
  s.animated_vec2("wind.vector_m_s", std::make_pair(0.0, 0.0), -200, 200, "air velocity (m/s)")
      .vec2("wind.target_m", std::nullopt, -1e4, 1e4, "air flows towards this point (13.4)")
      .number("wind.target_speed_m_s", 5, 0, 200, "air speed towards the target (m/s)")
      .optional_string("wind.flow_map", "flow map image (channels 0,1: 0..1 -> -scale..scale)")
      .number("wind.flow_scale_m_s", 5, 0, 200, "air speed of flow map value 0 or 1 (m/s)")
      .number("wind.drag_coefficient", 0.8, 0, 10, "drag coefficient of a cap");
  s.number("environment.humidity", 0.5, 0, 1, "relative humidity 0..1")
      .number("environment.temperature_c", 20, -40, 80, "air temperature (C)");
  s.number("retire.lifetime_s", 0.5, 0, 1e6, "time off the pane before removal (s)")
      .number("retire.min_volume_ul", 0.005, 1e-7, 100, "smaller drops join the film (uL)");
  s.list("drops", drop_item_schema(), "scripted initial drops");
  add_weather_keys(s);
  return s;
}

// The steps of params_from_config, one group of keys each (`source` locates errors).
namespace {

void read_time(const core::ResolvedConfig& c, TimeParams& t) {
  t.fps = c.number("time.fps");
  t.substeps = static_cast<int>(c.integer("time.substeps"));
  t.start_frame = c.integer("time.start_frame");
  t.preroll_s = c.number("time.preroll_s");
}

void read_pane(const core::ResolvedConfig& c, PaneParams& pane) {
  pane.width_m = c.number("pane.width_m");
  pane.height_m = c.number("pane.height_m");
  pane.tilt_deg = c.number("pane.tilt_deg");
  pane.drops_side = parse_drops_side(c.string("pane.drops_side"));
  pane.glass_thickness_m = c.number("pane.glass_thickness_mm") * 1e-3;
}

void read_surface(const core::ResolvedConfig& c, const core::Config* source, SurfaceParams& s) {
  s.advancing_deg = c.number("surface.advancing_deg");
  s.receding_deg = c.number("surface.receding_deg");
  if (s.receding_deg > s.advancing_deg) {
    fail(source, "surface.receding_deg",
         fmt::format("surface.receding_deg = {} is larger than surface.advancing_deg = {}; "
                     "expected receding <= advancing",
                     s.receding_deg, s.advancing_deg));
  }
  s.aff = c.number("surface.aff");
  s.roughness = c.number("surface.roughness");
  s.cell_m = c.number("surface.cell_mm") * 1e-3;
  if (c.has("surface.grid")) {
    const auto [cols, rows] = c.vec2("surface.grid");
    if (cols != std::floor(cols) || rows != std::floor(rows)) {
      fail(source, "surface.grid",
           fmt::format("surface.grid = [{}, {}] must be whole numbers of cells", cols, rows));
    }
    s.grid_cols = static_cast<int>(cols);
    s.grid_rows = static_cast<int>(rows);
  }
  if (c.has("surface.affinity_map")) s.affinity_map = c.string("surface.affinity_map");
  if (c.has("surface.run_mask")) s.run_mask = c.string("surface.run_mask");
  const std::string gradient = c.string("surface.affinity_gradient");
  s.gradient = gradient == "diagonal"     ? AffinityGradient::Diagonal
               : gradient == "vertical"   ? AffinityGradient::Vertical
               : gradient == "horizontal" ? AffinityGradient::Horizontal
                                          : AffinityGradient::None;
  std::tie(s.gradient_from, s.gradient_to) = c.vec2("surface.gradient_codes");
  s.heterogeneity = c.number("surface.heterogeneity");
  s.friction_beta = c.number("surface.friction_beta");
  s.dynamic_ratio = c.number("surface.dynamic_ratio");
  s.film_m = c.number("surface.film_um") * 1e-6;
  s.film_texel_m = c.number("surface.film_texel_mm") * 1e-3;
  s.film_bead_m = c.number("surface.film_bead_um") * 1e-6;
  s.shape_noise = c.number("surface.shape_noise");
  s.shape_pinning = c.number("surface.shape_pinning");
  s.merge_blend = c.number("surface.merge_blend");
  s.trail_min_m3 = c.number("surface.trail_min_ul") * 1e-9;
  s.trail_w2 = c.number("surface.trail_w2");
  s.meander = c.number("surface.meander");
  s.max_radius_m = c.number("surface.max_radius_mm") * 1e-3;
  s.bead_fraction = c.number("surface.bead_fraction");
}

void read_rain(const core::ResolvedConfig& c, const core::Config* source, RainParams& r) {
  r.rate_mm_h = c.animated("rain.rate_mm_h");
  if (c.has("rain.emit_mask")) r.emit_mask = c.string("rain.emit_mask");
  const std::string start = c.string("rain.start");
  r.start = start == "scatter" ? StartState::Scatter
            : start == "row"   ? StartState::Row
                               : StartState::None;
  r.start_count = static_cast<int>(c.integer("rain.start_count"));
  const auto [vmin, vmax] = c.vec2("rain.start_volume_ul");
  if (vmin > vmax) {
    fail(source, "rain.start_volume_ul",
         fmt::format("rain.start_volume_ul = [{}, {}]: expected [min, max] with min <= max", vmin,
                     vmax));
  }
  r.start_volume_min_m3 = vmin * 1e-9;
  r.start_volume_max_m3 = vmax * 1e-9;
  r.min_diameter_m = c.number("rain.min_diameter_mm") * 1e-3;
  r.max_diameter_m = c.number("rain.max_diameter_mm") * 1e-3;
  if (r.min_diameter_m >= r.max_diameter_m) {
    fail(source, "rain.min_diameter_mm",
         fmt::format("rain.min_diameter_mm = {} must be below rain.max_diameter_mm = {}",
                     r.min_diameter_m * 1e3, r.max_diameter_m * 1e3));
  }
  r.condensation_mm_h = c.number("rain.condensation_mm_h");
  r.condensation_volume_m3 = c.number("rain.condensation_volume_ul") * 1e-9;
}

void read_wind(const core::ResolvedConfig& c, WindParams& w) {
  w.vector_m_s = c.animated_vec2("wind.vector_m_s");
  if (c.has("wind.target_m")) {
    w.has_target = true;
    std::tie(w.target_x_m, w.target_y_m) = c.vec2("wind.target_m");
  }
  w.target_speed_m_s = c.number("wind.target_speed_m_s");
  if (c.has("wind.flow_map")) w.flow_map = c.string("wind.flow_map");
  w.flow_scale_m_s = c.number("wind.flow_scale_m_s");
  w.drag_coefficient = c.number("wind.drag_coefficient");
}

// The drops straight from the resolved tree: a scripted scene may hold 100k of them.
std::vector<ScriptedDrop> read_drops(const core::ResolvedConfig& c, const core::Config* source,
                                     const PaneParams& pane) {
  const core::ConfigNode* items = c.tree().find("drops");
  const core::ConfigNode* given = source ? source->root().find("drops") : nullptr;
  const bool check = given && given->is_sequence();
  if (!items) return {};
  std::vector<ScriptedDrop> drops;
  drops.reserve(items->size());
  for (std::size_t k = 0; k < items->size(); ++k) {
    if (check && k < given->size()) {
      const core::ConfigNode& item = given->items()[k];
      for (const char* key : {"x_m", "y_m", "volume_ul"}) {
        if (!item.find(key)) {
          fail(source, fmt::format("drops[{}]", k),
               fmt::format("drops[{}].{} is required", k, key));
        }
      }
    }
    ScriptedDrop d;
    for (const auto& entry : items->items()[k].entries()) {
      const double v = entry.value.to_double().value_or(0);
      if (entry.key == "x_m") d.x_m = v;
      if (entry.key == "y_m") d.y_m = v;
      if (entry.key == "volume_ul") d.volume_m3 = v * 1e-9;
      if (entry.key == "vx_m_s") d.vx_m_s = v;
      if (entry.key == "vy_m_s") d.vy_m_s = v;
    }
    // A scripted drop off the glass is a typo (5 for 0.5), not a drop that leaves at once.
    for (const auto& [axis, value, size] :
         {std::tuple{"x_m", d.x_m, pane.width_m}, std::tuple{"y_m", d.y_m, pane.height_m}}) {
      if (value < 0 || value > size) {
        const std::string key = fmt::format("drops[{}].{}", k, axis);
        fail(source, key,
             fmt::format("{} = {} is off the pane (0 to {} m, pane.{})", key, value, size,
                         axis[0] == 'x' ? "width_m" : "height_m"));
      }
    }
    drops.push_back(d);
  }
  return drops;
}

}  // namespace

SimParams params_from_config(const core::ResolvedConfig& c, const core::Config* source) {
  SimParams p;
  p.seed = static_cast<std::uint64_t>(c.integer("seed"));
  read_time(c, p.time);
  read_pane(c, p.pane);
  read_surface(c, source, p.surface);
  read_rain(c, source, p.rain);
  read_wind(c, p.wind);
  p.environment.humidity = c.number("environment.humidity");
  p.environment.temperature_c = c.number("environment.temperature_c");
  p.retire.lifetime_s = c.number("retire.lifetime_s");
  p.retire.min_volume_m3 = c.number("retire.min_volume_ul") * 1e-9;
  read_weather_keys(c, p);
  p.drops = read_drops(c, source, p.pane);
  return p;
}

}  // namespace rivulet::sim
