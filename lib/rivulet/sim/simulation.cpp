// The simulation stepper: DESIGN.md "Simulation model" steps 2-9 in their fixed order.
#include "rivulet/sim/simulation.h"

#include <algorithm>
#include <cmath>

#include <oneapi/tbb/blocked_range.h>
#include <oneapi/tbb/parallel_for.h>

#include "rivulet/core/error.h"
#include "rivulet/core/rng.h"
#include "rivulet/sim/constants.h"
#include "rivulet/sim/contact_line.h"
#include "rivulet/sim/detachment.h"
#include "rivulet/sim/evaporation.h"
#include "rivulet/sim/friction.h"
#include "rivulet/sim/meander.h"
#include "rivulet/sim/pinning.h"
#include "rivulet/sim/puddle.h"
#include "rivulet/sim/rivulet.h"
#include "rivulet/sim/run_mask.h"
#include "rivulet/sim/split.h"
#include "rivulet/sim/wind.h"

namespace rivulet::sim {

namespace {
constexpr double kDeg = kPi / 180.0;
constexpr std::uint8_t kPath = 1, kTiny = 2, kDetached = 4, kMoved = 8;
constexpr std::size_t kParallelGrain = 2048, kBlock = 16384;
constexpr int kFilmFrames = 4;
// the drops under a fifth of its size a drop sweeps up feed it over this many of its contact
// diameters of travel (rivulet.h)
constexpr double kFeedDiameters = 2;

SurfaceGrid make_grid(const SimParams& p) {
  int cols = p.surface.grid_cols, rows = p.surface.grid_rows;
  if (cols <= 0 || rows <= 0) {
    cols = std::max(1, static_cast<int>(std::lround(p.pane.width_m / p.surface.cell_m)));
    rows = std::max(1, static_cast<int>(std::lround(p.pane.height_m / p.surface.cell_m)));
  }
  return SurfaceGrid(cols, rows, p.pane.width_m, p.pane.height_m);
}
}  // namespace

Simulation::Simulation(SimParams params, SimMaps maps)
    : params_(std::move(params)),
      maps_(std::move(maps)),
      grid_(make_grid(params_)),
      film_(params_.pane.width_m, params_.pane.height_m, params_.surface.film_texel_m) {
  with_context("wind.flow_map '" + params_.wind.flow_map + "'",
               [&] { check_flow_map(maps_.flow); });
  field_ = SurfaceField(params_, maps_.affinity, grid_);
  field_.fill_grid_affinity(grid_);
  dt_ = 1.0 / (params_.time.fps * params_.time.substeps);
  tilt_rad_ = params_.pane.tilt_deg * kDeg;
  sin_tilt_ = std::sin(tilt_rad_);
  g_tangential_ = kGravity_m_s2 * sin_tilt_;
  if (std::abs(g_tangential_) < 1e-12) g_tangential_ = 0;
  evap_drive_ =
      evaporation_drive_kg_m_s(params_.environment.humidity, params_.environment.temperature_c);
  max_radius_m_ = params_.surface.max_radius_m;
  puddle_scale_m_ = sim::puddle_height_m(kPi, tilt_rad_);
  max_steer_rad_ = std::atan(params_.surface.meander);
  air_pane_x_m_s_ =
      params_.wind.boundary_factor * (params_.wind.air_m_s[0] - params_.pane.velocity_m_s[0]);
  air_pane_y_m_s_ =
      params_.wind.boundary_factor * (params_.wind.air_m_s[1] - params_.pane.velocity_m_s[1]);
  kaneda_.m_min_kg = kWaterDensity_kg_m3 * params_.surface.trail_min_m3;
  kaneda_.w2 = params_.surface.trail_w2;
  preroll_frames_ =
      static_cast<std::int64_t>(std::ceil(params_.time.preroll_s * params_.time.fps - 1e-9));
  state_.frame = first_simulated_frame() - 1;
  const auto& w = params_.wind;
  wind_active_ = !w.vector_m_s.x().is_constant() || !w.vector_m_s.y().is_constant() ||
                 w.vector_m_s.at(0)[0] != 0 || w.vector_m_s.at(0)[1] != 0 || w.has_target ||
                 !maps_.flow.empty() || air_pane_x_m_s_ != 0 || air_pane_y_m_s_ != 0;
  emit_initial();
}

std::int64_t Simulation::first_simulated_frame() const {
  return params_.time.start_frame - preroll_frames_;
}

double Simulation::radius_of(double volume_m3, const SurfaceProps& p) const {
  if (puddle_scale_m_ <= 0) return std::cbrt(p.cap_k * volume_m3);
  return drop_base_radius_m(volume_m3, p.cap_k, p.tan_half, puddle_scale_m_ * p.sin_half);
}

double Simulation::base_radius_m(const Droplet& d) const {
  return radius_of(d.volume_m3, field_.at(d.x_m, d.y_m));
}

double Simulation::puddle_height_m(double contact_angle_rad) const {
  return sim::puddle_height_m(contact_angle_rad, tilt_rad_);
}

void Simulation::advance_to(std::int64_t frame) {
  while (state_.frame < frame) step_frame();
}

void Simulation::step_frame() {
  const std::int64_t frame = state_.frame + 1;
  for (int s = 0; s < params_.time.substeps; ++s) substep(frame, s);
  // the film thins slowly (10 um in a minute and a half): every kFilmFrames frames is enough,
  // on absolute frame numbers so that a resumed run keeps the schedule
  if (frame % kFilmFrames == 0) evaporate_film(kFilmFrames / params_.time.fps);
  state_.frame = frame;
}

void Simulation::substep(std::int64_t frame, int s) {
  const double frame_time =
      static_cast<double>(frame - 1) + static_cast<double>(s + 1) / params_.time.substeps;
  substep_ = s;
  const std::size_t before_emit = state_.drops.size();
  emit(frame_time);
  const std::size_t n = state_.drops.size();
  // condensation's growth share, booked here for all n drops (each gets exactly this much)
  state_.budget.emitted_m3 += condense_per_drop_m3_ * static_cast<double>(n);
  radius_.resize(n);
  x_prev_.resize(n);
  y_prev_.resize(n);
  evap_.resize(n);
  flags_.resize(n);
  alive_.assign(n, 1);
  active_.assign(n, 0);
  // new drops are tested for merging; on the run's first substep so are the scripted and
  // start-state drops, which were placed before it
  const bool first = frame == first_simulated_frame() && s == 0;
  std::fill(active_.begin() + static_cast<std::ptrdiff_t>(first ? 0 : before_emit), active_.end(),
            1);
  spawned_.clear();
  // Block by block, so a block's drops are still in cache when they settle. update_drops never
  // reads what settle writes (film, counters, new drops), so this is the same as updating all
  // drops first, whatever the thread count.
  for (std::size_t begin = 0; begin < n; begin += kBlock) {
    const std::size_t end = std::min(n, begin + kBlock);
    if (end - begin >= 2 * kParallelGrain) {
      tbb::parallel_for(tbb::blocked_range<std::size_t>(begin, end, kParallelGrain),
                        [&](const tbb::blocked_range<std::size_t>& r) {
                          update_drops(r.begin(), r.end(), frame_time);
                        });
    } else {
      update_drops(begin, end, frame_time);
    }
    for (std::size_t i = begin; i < end; ++i) settle(i);
  }
  for (const Droplet& d : spawned_) {
    state_.drops.push_back(d);
    radius_.push_back(base_radius_m(d));
    alive_.push_back(1);
    active_.push_back(1);
  }
  merge_and_compact();
}

// Steps 2-5 for drops [begin, end): each drop reads only itself, the surface and the film,
// and writes only itself and its scratch entries.
void Simulation::update_drops(std::size_t begin, std::size_t end, double frame_time) {
  const SurfaceParams& sp = params_.surface;
  const double dt = dt_;
  const double kr = 1.0 - sp.roughness;
  for (std::size_t i = begin; i < end; ++i) {
    Droplet& d = state_.drops[i];
    x_prev_[i] = d.x_m;
    y_prev_[i] = d.y_m;
    std::uint8_t flags = 0;
    const SurfaceProps& p = field_.at(d.x_m, d.y_m);
    d.volume_m3 += condense_per_drop_m3_;
    double a;
    if (puddle_scale_m_ > 0) {
      const DropShape shape =
          drop_shape(d.volume_m3, p.mean_rad, p.cap_k, p.tan_half, puddle_scale_m_ * p.sin_half);
      a = shape.base_radius_m;
      d.contact_angle_rad = shape.apparent_angle_rad;
    } else {
      a = std::cbrt(p.cap_k * d.volume_m3);
      d.contact_angle_rad = p.mean_rad;
    }
    double dv = 0;
    if (evap_drive_ > 0) {
      dv = std::min(d.volume_m3, kPi * a * evap_drive_ * p.evap_shape * dt / kWaterDensity_kg_m3);
    }
    evap_[i] = dv;
    radius_[i] = d.volume_m3 > 0 ? a * (1.0 - dv / (3.0 * d.volume_m3)) : 0.0;  // to O(dv^2)
    d.volume_m3 -= dv;
    d.age_s += dt;
    if (d.volume_m3 < params_.retire.min_volume_m3) {
      flags_[i] = kTiny;
      continue;
    }
    const double m = kWaterDensity_kg_m3 * d.volume_m3;
    if (!on_pane(d.x_m, d.y_m)) {  // off the edge: falling away, no contact line
      d.off_pane_s += dt;
      d.vy_m_s -= g_tangential_ * dt;
      d.x_m += d.vx_m_s * dt;
      d.y_m += d.vy_m_s * dt;
      flags_[i] = kMoved;
      continue;
    }
    const double w = 2.0 * a;
    Vec2 force{0.0, -m * g_tangential_ * kr};
    double damping = 0;
    if (wind_active_) {
      Vec2 u = wind_velocity_m_s(params_.wind, maps_.flow, params_.pane.width_m,
                                 params_.pane.height_m, d.x_m, d.y_m, frame_time);
      u.x += air_pane_x_m_s_;
      u.y += air_pane_y_m_s_;
      const double drag =
          drag_damping_kg_s(cap_frontal_area_m2(a, p.mean_rad), params_.wind.drag_coefficient,
                            {u.x - d.vx_m_s, u.y - d.vy_m_s});
      force.x += drag * u.x * kr;
      force.y += drag * u.y * kr;
      damping += drag * kr;
    }
    const double retention = kFurmidgeK * w * kWaterSurfaceTension_N_m * p.cos_difference;
    if (!d.moving && starts_sliding(std::sqrt(force.x * force.x + force.y * force.y), retention)) {
      d.moving = true;
    }
    if (d.moving && d.steer_tan != 0) {  // meander: turn the drive by the heading's angle
      const Vec2 drive = force;
      force.x -= d.steer_tan * drive.y;
      force.y += d.steer_tan * drive.x;
    }
    if (d.moving) {
      const FrictionStep step = implicit_friction_step(
          {d.vx_m_s, d.vy_m_s}, force, m, contact_line_damping_kg_s(sp.friction_beta, w) + damping,
          sp.dynamic_ratio * retention, dt);
      d.vx_m_s = step.velocity_m_s.x;
      d.vy_m_s = step.velocity_m_s.y;
      if (step.stopped) d.moving = false;
      const double x_to = d.x_m + d.vx_m_s * dt, y_to = d.y_m + d.vy_m_s * dt;
      if (may_run_to(maps_.run_mask, x_to, y_to, params_.pane.width_m, params_.pane.height_m)) {
        d.x_m = x_to;
        d.y_m = y_to;
        flags |= kMoved;
      } else {  // a barrier of the run mask: the drop stops at its edge
        d.vx_m_s = d.vy_m_s = 0;
        d.moving = false;
      }
    }
    if (tilt_rad_ > 0.5 * kPi && detaches(m, tilt_rad_, a, p.mean_rad)) flags |= kDetached;
    if (flags & kMoved) flags |= kPath;
    update_shape(d, p, a, std::sqrt(d.vx_m_s * d.vx_m_s + d.vy_m_s * d.vy_m_s));
    flags_[i] = flags;
  }
}

// Steps 6, 8, 9 for drop i, in index order: bookkeeping, deposit and pick-up per cell crossed,
// beads, split, retire.
void Simulation::settle(std::size_t i) {
  Droplet& d = state_.drops[i];
  WaterBudget& b = state_.budget;
  b.evaporated_m3 += evap_[i];
  const std::uint8_t flags = flags_[i];
  if (flags & kTiny) {  // a residue too small to be a drop joins the film (or evaporates off it)
    const double joined = on_pane(d.x_m, d.y_m) ? film_.add_at(d.x_m, d.y_m, d.volume_m3) : 0.0;
    b.removed_m3 += d.volume_m3 - joined;
    alive_[i] = 0;
    return;
  }
  if ((flags & kDetached) || d.off_pane_s >= params_.retire.lifetime_s) {
    b.removed_m3 += d.volume_m3;
    alive_[i] = 0;
    return;
  }
  bool rivulet = false;
  if (flags & kPath) {
    rivulet = wet_path(i);
    if (d.volume_m3 <= 0) {
      alive_[i] = 0;
      return;
    }
    active_[i] = 1;
  }
  if ((flags & kMoved) || condense_per_drop_m3_ > 0) active_[i] = 1;  // moved or grew
  shed(i, rivulet);
}

// Pearls, the art-direction split and the meander's next heading of running drop i (only a
// running drop ever sheds water, and only behind it; a drop at the head of a rivulet passes its
// water on through it, not as pearls).
void Simulation::shed(std::size_t i, bool rivulet) {
  Droplet& d = state_.drops[i];
  if (!d.moving || !on_pane(d.x_m, d.y_m)) {
    d.bead_travel_m = 0;
    d.steer_travel_m = -1;
    d.steer_tan = 0;
    return;
  }
  const SurfaceProps& p = field_.at(d.x_m, d.y_m);
  const double speed = std::sqrt(d.vx_m_s * d.vx_m_s + d.vy_m_s * d.vy_m_s);
  if (speed > p.pearl_speed_m_s && !rivulet) {
    d.bead_travel_m += speed * dt_;
    const double spacing = 2.0 * radius_[i];
    const double frac = params_.surface.bead_fraction;
    while (d.bead_travel_m >= spacing && frac > 0 &&
           d.volume_m3 * frac >= params_.retire.min_volume_m3) {
      spawned_.push_back(shed_bead(d, frac, p.cap_k, state_.next_id++));
      d.bead_travel_m -= spacing;
      radius_[i] = std::cbrt(p.cap_k * d.volume_m3);
    }
  } else {
    d.bead_travel_m = 0;
  }
  radius_[i] = base_radius_m(d);
  if (max_radius_m_ > 0 && radius_[i] > max_radius_m_ && speed > 0) {  // Algorithm 4
    spawned_.push_back(split_in_two(d, p.cap_k, state_.next_id++));
    radius_[i] = base_radius_m(d);
    active_[i] = 1;
  }
  if (d.steer_travel_m >= 0) d.steer_travel_m += speed * dt_;
  if (d.steer_travel_m < 0 || d.steer_travel_m >= 2.0 * radius_[i]) {
    decide_heading(d, radius_[i]);
    d.steer_travel_m = 0;
  }
}

// Algorithm 2 over a fan of headings around the direction of motion, read one contact
// diameter ahead (meander.h).
void Simulation::decide_heading(Droplet& d, double radius_m) {
  const double speed = std::hypot(d.vx_m_s, d.vy_m_s);
  if (!(speed > 0) || max_steer_rad_ <= 0) {
    d.steer_tan = 0;
    return;
  }
  const double ux = d.vx_m_s / speed, uy = d.vy_m_s / speed;
  core::Rng rng({params_.seed, state_.frame + 1, static_cast<std::uint32_t>(substep_), d.id,
                 core::RngPurpose::Meander});
  const auto offsets = meander_offsets_rad(max_steer_rad_, rng.uniform(-0.5, 0.5));
  MeanderFan fan;
  const double reach = 2.0 * radius_m;
  bool uniform = true;
  for (int k = 0; k < kMeanderHeadings; ++k) {
    const double c = std::cos(offsets[k]), s = std::sin(offsets[k]);
    const double px = d.x_m + reach * (ux * c - uy * s), py = d.y_m + reach * (ux * s + uy * c);
    MeanderProbe& probe = fan[k];
    probe.offset_rad = offsets[k];
    probe.exists = on_pane(px, py);
    if (probe.exists) {
      probe.film_m = film_.at_point(px, py);
      probe.affinity = field_.affinity_smooth(px, py);
    }
    uniform = uniform && probe.exists && probe.film_m == fan[0].film_m &&
              probe.affinity == fan[0].affinity;
  }
  // nothing to choose between (uniform dry glass): straight on
  d.steer_tan = uniform ? 0.0 : std::tan(offsets[choose_heading(fan, tilt_rad_, max_steer_rad_)]);
}

// The shape law of contact_line.h: running drops stretch with their capillary number and grow a
// rear corner, resting ones relax toward round within the pinning band; at the line's own rate.
void Simulation::update_shape(Droplet& d, const SurfaceProps& p, double a, double speed) {
  const SurfaceParams& sp = params_.surface;
  const ContactLine target =
      d.moving && speed > 0 ? running_shape(kWaterViscosity_Pa_s * speed / kWaterSurfaceTension_N_m,
                                            d.vx_m_s / speed, d.vy_m_s / speed, p.shape)
                            : resting_shape(d.shape, p.shape, sp.shape_pinning, sp.shape_noise);
  const double tau = shape_relax_time_s(a, p.mean_rad, sp.friction_beta);
  relax_toward(d.shape, target, dt_ / (tau + dt_));
}

// The water per metre of path drop d is fed (the film it took up over its last substep, and the
// small drops it swept up spread over `feed_length_m`), and the rivulet cross-section it lays:
// that, once its tail is a cusp (past the pearling onset) and the feed reaches the onset of
// rivulet.h for its width; else 0.
double Simulation::rivulet_section_m2(const Droplet& d, const SurfaceProps& p, double width_m,
                                      double feed_length_m) const {
  if (!d.moving || !(d.fed_m3 > 0 || d.took_m2 > 0)) return 0;
  const double speed = std::hypot(d.vx_m_s, d.vy_m_s);
  if (speed <= p.pearl_speed_m_s) return 0;  // only a cusped tail passes water on
  const double section = d.took_m2 + d.fed_m3 / feed_length_m;
  return section >= rivulet_onset_section_m2(speed, sin_tilt_, p.receding_rad, width_m) ? section
                                                                                        : 0.0;
}

// Alg. 2 step 1 and thesis 9.2 on the fine film: drop i takes up the film its footprint sweeps
// and lays Kaneda's remaining mass behind it, per unit length of its path, as wide as it is; or,
// fed above the onset, the rivulet that water makes (rivulet.h). Returns whether it laid one.
bool Simulation::wet_path(std::size_t i) {
  Droplet& d = state_.drops[i];
  const double x0 = x_prev_[i], y0 = y_prev_[i];
  const double length = std::hypot(d.x_m - x0, d.y_m - y0);
  if (!(length > 0)) return false;
  const double half_w = radius_[i] * footprint_half_width(d.shape);
  // swept-up drops feed it over kFeedDiameters contact diameters of travel
  const double feed_length = kFeedDiameters * 2 * radius_[i];
  const SurfaceProps& p = field_.at(d.x_m, d.y_m);
  const double section = rivulet_section_m2(d, p, 2 * half_w, feed_length);
  const double fade = std::exp(-length / feed_length);
  const double fed_now_m3 = d.fed_m3 * (1 - fade);
  d.fed_m3 *= fade;
  FilmLayer::Swept s;
  double band_half_w = half_w;
  if (section > 0) {
    const double theta = p.receding_rad;
    const double ridge_half_w = 0.5 * rivulet_width_m(section, theta);
    band_half_w = std::max(half_w, ridge_half_w);
    // it passes on all it takes up and what the drops it swept up feed it now
    s = film_.pass_on_band(x0, y0, d.x_m, d.y_m, band_half_w, ridge_half_w,
                           std::min(fed_now_m3, 0.5 * d.volume_m3));
  } else {
    // what a cell as wide as the trail would keep (Kaneda's m' with m_max over w x w), as a
    // thickness over it: laid on each texel the band covers, in the pass that takes up the
    // film already there
    const double w = 2 * half_w;
    KanedaParams k = kaneda_;
    k.m_max_kg = kWaterDensity_kg_m3 * params_.surface.film_m * w * w;
    const double factor = field_.affinity_smooth(x0, y0) / kReferenceAffinity;  // no cell edges
    const double left_m3 =
        remaining_mass_kg(kWaterDensity_kg_m3 * d.volume_m3, factor, k) / kWaterDensity_kg_m3;
    s = film_.sweep_band(x0, y0, d.x_m, d.y_m, half_w, left_m3 / (w * w), d.volume_m3);
  }
  d.volume_m3 += s.taken_m3 - s.laid_m3;
  // per metre: the mean over the band's texels (not its own, a texel back) times its width, which
  // a whole number of texel rows makes steadier than a division by the path's length
  const double front_m2 = static_cast<double>(s.front_texels) * film_.texel_area_m2();
  d.took_m2 = front_m2 > 0 ? (s.taken_m3 - s.taken_back_m3) / front_m2 * 2 * band_half_w : 0.0;
  return section > 0;
}

// A film tile that has thinned below surface.film_bead_um everywhere dewets: its water gathers
// into one drop at its centre of mass (when that is a drop, not a residue).
void Simulation::bead_film() {
  const double texel = film_.texel_m(), area = film_.texel_area_m2();
  const int n = FilmLayer::kTile;
  for (const std::size_t index : thin_tiles_) {
    const FilmLayer::Tile t = film_.tile(index);
    double sum = 0, sx = 0, sy = 0;
    for (int k = 0; k < FilmLayer::kTileTexels; ++k) {
      const double v = t.texels[k];
      sum += v;
      sx += v * (t.tile_col * n + k % n + 0.5);
      sy += v * (t.tile_row * n + k / n + 0.5);
    }
    if (sum * FilmLayer::kUnit_m * area < params_.retire.min_volume_m3) continue;
    const double x = sx / sum * texel, y = sy / sum * texel;
    if (!on_pane(x, y)) continue;
    const double volume = film_.clear_tile(t.tile_col, t.tile_row);
    state_.drops.push_back(new_drop(x, y, volume, 0, 0));
  }
}

void Simulation::merge_and_compact() {
  for (int pass = 0; pass < 8; ++pass) {
    if (merger_.merge(state_.drops, radius_, active_, alive_, params_.pane.width_m,
                      params_.pane.height_m) == 0) {
      break;
    }
    for (std::size_t i = 0; i < state_.drops.size(); ++i) {
      if (active_[i]) radius_[i] = base_radius_m(state_.drops[i]);
    }
  }
  std::size_t out = 0;
  for (std::size_t i = 0; i < state_.drops.size(); ++i) {
    if (!alive_[i]) continue;
    if (out != i) state_.drops[out] = state_.drops[i];
    ++out;
  }
  state_.drops.resize(out);
}

// The film's evaporation over dt, and the beading of the tiles it leaves thin.
void Simulation::evaporate_film(double dt) {
  const double loss_m = film_evaporation_kg_m2_s(evap_drive_) * dt / kWaterDensity_kg_m3;
  state_.budget.evaporated_m3 += film_.evaporate(loss_m, params_.surface.film_bead_m, &thin_tiles_);
  bead_film();
}

FrameStats Simulation::stats() const {
  FrameStats s;
  s.frame = state_.frame;
  s.drops = state_.drops.size();
  double covered = 0;
  for (const Droplet& d : state_.drops) {
    s.moving += d.moving ? 1 : 0;
    s.drops_m3 += d.volume_m3;
    if (on_pane(d.x_m, d.y_m)) {
      const double a = base_radius_m(d);
      covered += kPi * a * a;
    }
  }
  s.film_m3 = film_.volume_m3();
  s.coverage = std::min(1.0, covered / (params_.pane.width_m * params_.pane.height_m));
  s.budget = state_.budget;
  return s;
}

SimState Simulation::snapshot() const {
  SimState s = state_;
  s.film_cols = film_.cols();
  s.film_rows = film_.rows();
  for (const FilmLayer::Tile& t : film_.tiles()) {
    s.film_tiles.push_back(t.tile_col);
    s.film_tiles.push_back(t.tile_row);
    s.film_texels.insert(s.film_texels.end(), t.texels, t.texels + FilmLayer::kTileTexels);
  }
  return s;
}

void Simulation::restore(SimState state) {
  if (state.film_cols != film_.cols() || state.film_rows != film_.rows()) {
    throw ValueError("checkpoint film has " + std::to_string(state.film_cols) + " x " +
                     std::to_string(state.film_rows) + " texels, the config's has " +
                     std::to_string(film_.cols()) + " x " + std::to_string(film_.rows()));
  }
  const std::size_t tiles = state.film_tiles.size() / 2;
  if (state.film_tiles.size() != 2 * tiles ||
      state.film_texels.size() != tiles * FilmLayer::kTileTexels) {
    throw ValueError("checkpoint film tiles and texels do not match");
  }
  FilmLayer film(params_.pane.width_m, params_.pane.height_m, params_.surface.film_texel_m);
  for (std::size_t t = 0; t < tiles; ++t) {
    const std::int32_t col = state.film_tiles[2 * t], row = state.film_tiles[2 * t + 1];
    if (col < 0 || row < 0 || col >= film.tile_cols() || row >= film.tile_rows()) {
      throw ValueError("checkpoint film tile (" + std::to_string(col) + ", " + std::to_string(row) +
                       ") lies outside the film");
    }
    film.set_tile(col, row, state.film_texels.data() + t * FilmLayer::kTileTexels);
  }
  film_ = std::move(film);
  state.film_tiles.clear();
  state.film_texels.clear();
  state_ = std::move(state);
}

}  // namespace rivulet::sim
