// The simulation stepper: DESIGN.md "Simulation model" steps 2-9 in their fixed order.
#include "rivulet/sim/simulation.h"

#include <algorithm>
#include <cmath>

#include <oneapi/tbb/blocked_range.h>
#include <oneapi/tbb/parallel_for.h>

#include "rivulet/core/error.h"
#include "rivulet/core/rng.h"
#include "rivulet/sim/constants.h"
#include "rivulet/sim/detachment.h"
#include "rivulet/sim/evaporation.h"
#include "rivulet/sim/friction.h"
#include "rivulet/sim/grid_walk.h"
#include "rivulet/sim/meander.h"
#include "rivulet/sim/pinning.h"
#include "rivulet/sim/puddle.h"
#include "rivulet/sim/run_mask.h"
#include "rivulet/sim/split.h"
#include "rivulet/sim/wind.h"

namespace rivulet::sim {

namespace {
constexpr double kDeg = kPi / 180.0;
constexpr std::uint8_t kCrossed = 1, kTiny = 2, kDetached = 4, kMoved = 8;
constexpr std::size_t kParallelGrain = 2048, kBlock = 16384;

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
    : params_(std::move(params)), maps_(std::move(maps)), grid_(make_grid(params_)) {
  with_context("wind.flow_map '" + params_.wind.flow_map + "'",
               [&] { check_flow_map(maps_.flow); });
  field_ = SurfaceField(params_, maps_.affinity, grid_);
  field_.fill_grid_affinity(grid_);
  dt_ = 1.0 / (params_.time.fps * params_.time.substeps);
  tilt_rad_ = params_.pane.tilt_deg * kDeg;
  g_tangential_ = kGravity_m_s2 * std::sin(tilt_rad_);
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
  kaneda_.m_max_kg = kWaterDensity_kg_m3 * params_.surface.film_m * grid_.cell_area_m2();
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
  evaporate_film(1.0 / params_.time.fps);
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
  std::fill(active_.begin() + static_cast<std::ptrdiff_t>(before_emit), active_.end(), 1);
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
    if (flags & kMoved) {
      const bool left = !on_pane(d.x_m, d.y_m);
      if (left || grid_.col_of(d.x_m) != grid_.col_of(x_prev_[i]) ||
          grid_.row_of(d.y_m) != grid_.row_of(y_prev_[i])) {
        flags |= kCrossed;
      }
    }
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
    if (on_pane(d.x_m, d.y_m) && d.volume_m3 > 0) {
      grid_.film_m[grid_.index(grid_.col_of(d.x_m), grid_.row_of(d.y_m))] +=
          d.volume_m3 / grid_.cell_area_m2();
    } else {
      b.removed_m3 += d.volume_m3;
    }
    alive_[i] = 0;
    return;
  }
  if ((flags & kDetached) || d.off_pane_s >= params_.retire.lifetime_s) {
    b.removed_m3 += d.volume_m3;
    alive_[i] = 0;
    return;
  }
  if (flags & kCrossed) {
    cross_cells(i);
    if (d.volume_m3 <= 0) {
      alive_[i] = 0;
      return;
    }
    active_[i] = 1;
  }
  if ((flags & kMoved) || condense_per_drop_m3_ > 0) active_[i] = 1;  // moved or grew
  shed(i);
}

// Pearls, the art-direction split and the meander's next heading of running drop i (only a
// running drop ever sheds water, and only behind it).
void Simulation::shed(std::size_t i) {
  Droplet& d = state_.drops[i];
  if (!d.moving || !on_pane(d.x_m, d.y_m)) {
    d.bead_travel_m = 0;
    d.steer_travel_m = -1;
    d.steer_tan = 0;
    return;
  }
  const SurfaceProps& p = field_.at(d.x_m, d.y_m);
  const double speed = std::sqrt(d.vx_m_s * d.vx_m_s + d.vy_m_s * d.vy_m_s);
  if (speed > p.pearl_speed_m_s) {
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
      probe.film_m = grid_.film_m[grid_.index(grid_.col_of(px), grid_.row_of(py))];
      probe.affinity = field_.affinity_smooth(px, py);
    }
    uniform = uniform && probe.exists && probe.film_m == fan[0].film_m &&
              probe.affinity == fan[0].affinity;
  }
  // nothing to choose between (uniform dry glass): straight on
  d.steer_tan = uniform ? 0.0 : std::tan(offsets[choose_heading(fan, tilt_rad_, max_steer_rad_)]);
}

void Simulation::cross_cells(std::size_t i) {
  Droplet& d = state_.drops[i];
  const double x0 = x_prev_[i], y0 = y_prev_[i];
  if (on_pane(x0, y0)) {
    d.cell = static_cast<std::int32_t>(grid_.index(grid_.col_of(x0), grid_.row_of(y0)));
  }
  const double speed = std::hypot(d.vx_m_s, d.vy_m_s);
  const double ux = speed > 0 ? std::abs(d.vx_m_s) / speed : 0.0;
  const double uy = speed > 0 ? std::abs(d.vy_m_s) / speed : 1.0;
  const double path = ux * grid_.cell_width_m() + uy * grid_.cell_height_m();
  walk_cells(grid_, x0, y0, d.x_m, d.y_m, [&](int ci, int cj) {
    if (d.volume_m3 <= 0) return;
    if (d.cell >= 0) deposit(d, static_cast<std::size_t>(d.cell));
    if (d.volume_m3 <= 0) return;
    const std::size_t c = grid_.index(ci, cj);
    // Alg. 2 step 1: pick up the water of the part of the cell the drop sweeps
    const double a = base_radius_m(d);
    const double share = std::min(1.0, 2.0 * a * path / grid_.cell_area_m2());
    const double taken = share * grid_.film_m[c];
    grid_.film_m[c] -= taken;
    d.volume_m3 += taken * grid_.cell_area_m2();
    d.cell = static_cast<std::int32_t>(c);
  });
  if (!on_pane(d.x_m, d.y_m) && d.volume_m3 > 0) {
    if (d.cell >= 0) deposit(d, static_cast<std::size_t>(d.cell));
    d.cell = -1;
  }
}

void Simulation::deposit(Droplet& d, std::size_t cell) {
  const double f = grid_.affinity[cell] / kReferenceAffinity;
  const double left_kg = remaining_mass_kg(kWaterDensity_kg_m3 * d.volume_m3, f, kaneda_);
  double left_m3 = left_kg / kWaterDensity_kg_m3;
  if (left_m3 >= d.volume_m3) left_m3 = d.volume_m3;
  grid_.film_m[cell] += left_m3 / grid_.cell_area_m2();
  d.volume_m3 -= left_m3;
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

void Simulation::evaporate_film(double dt) {
  const double loss_m = film_evaporation_kg_m2_s(evap_drive_) * dt / kWaterDensity_kg_m3;
  if (loss_m <= 0) return;
  const double area = grid_.cell_area_m2();
  for (double& f : grid_.film_m) {
    const double lost = std::min(f, loss_m);
    f -= lost;
    state_.budget.evaporated_m3 += lost * area;
  }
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
  s.film_m3 = grid_.film_volume_m3();
  s.coverage = std::min(1.0, covered / (params_.pane.width_m * params_.pane.height_m));
  s.budget = state_.budget;
  return s;
}

SimState Simulation::snapshot() const {
  SimState s = state_;
  s.film_m = grid_.film_m;
  return s;
}

void Simulation::restore(SimState state) {
  if (state.film_m.size() != grid_.film_m.size()) {
    throw ValueError("checkpoint grid has " + std::to_string(state.film_m.size()) +
                     " cells, the config's has " + std::to_string(grid_.film_m.size()));
  }
  grid_.film_m = std::move(state.film_m);
  state.film_m.clear();
  state_ = std::move(state);
}

}  // namespace rivulet::sim
