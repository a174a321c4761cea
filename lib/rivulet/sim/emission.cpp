// Emission (DESIGN.md step 1): scripted drops, the thesis's start states (16.3: random scatter,
// a row across the top), rain from rain.rate_mm_h with Marshall-Palmer flux sizes caught from
// its direction (rain_catch.h) and splashing (splash.h), and condensation as breath figures
// (breath_figure.h). Every draw is keyed by the emission's own index, so
// emission does not depend on thread count or on how the run was split.
#include <algorithm>
#include <array>
#include <cmath>

#include "rivulet/core/rng.h"
#include "rivulet/sim/breath_figure.h"
#include "rivulet/sim/rain.h"
#include "rivulet/sim/rain_catch.h"
#include "rivulet/sim/simulation.h"
#include "rivulet/sim/splash.h"

namespace rivulet::sim {

namespace {
constexpr double kMmPerHourToMPerS = 1e-3 / 3600.0;
constexpr int kMaskTries = 16;
}  // namespace

Droplet Simulation::new_drop(double x, double y, double volume_m3, double vx, double vy) {
  Droplet d;
  d.id = state_.next_id++;
  d.x_m = x;
  d.y_m = y;
  d.vx_m_s = vx;
  d.vy_m_s = vy;
  d.volume_m3 = volume_m3;
  d.contact_angle_rad = field_.at(x, y).mean_rad;
  d.moving = vx != 0 || vy != 0;
  d.shape.noise = d.moving ? 0.0 : params_.surface.shape_noise;  // pinned where it lands
  return d;
}

void Simulation::add_drop(double x, double y, double volume_m3, double vx, double vy) {
  state_.drops.push_back(new_drop(x, y, volume_m3, vx, vy));
  state_.budget.emitted_count += 1;
  state_.budget.emitted_m3 += volume_m3;
}

void Simulation::emit_initial() {
  for (const ScriptedDrop& s : params_.drops)
    add_drop(s.x_m, s.y_m, s.volume_m3, s.vx_m_s, s.vy_m_s);
  const RainParams& r = params_.rain;
  const double w = params_.pane.width_m, h = params_.pane.height_m;
  for (int k = 0; k < (r.start == StartState::None ? 0 : r.start_count); ++k) {
    core::Rng rng({params_.seed, 0, 0, static_cast<std::uint64_t>(k), core::RngPurpose::Scatter});
    const double volume = rng.uniform(r.start_volume_min_m3, r.start_volume_max_m3);
    double x, y;
    if (r.start == StartState::Scatter) {
      x = rng.uniform(0.0, w);
      y = rng.uniform(0.0, h);
    } else {
      const double spacing = w / r.start_count;
      x = (k + 0.5) * spacing;
      y = std::max(0.5 * h, h - 0.5 * std::min(spacing, 0.02 * h));
    }
    add_drop(x, y, volume, 0, 0);
  }
}

void Simulation::emit(double frame_time) {
  emit_rain(frame_time);
  emit_condensation();
}

// Rain through a horizontal surface at rain.rate_mm_h, caught by the pane per size class as
// rain_catch.h says: sizes are drawn from the flux distribution, the water owed grows with the
// largest catch factor, and each drop drawn lands with probability c(D) / c_max, which leaves
// exactly R c(D) per size class on the pane.
void Simulation::emit_rain(double frame_time) {
  const RainParams& r = params_.rain;
  const double w = params_.pane.width_m, h = params_.pane.height_m;
  const double rate = std::max(0.0, r.rate_mm_h.at(frame_time));
  if (rate <= 0) return;
  const RainGeometry geometry = rain_geometry(params_.pane, params_.wind);
  const double c_max = max_catch_factor(geometry, r.min_diameter_m, r.max_diameter_m);
  if (c_max <= 0) return;
  state_.rain_owed_m3 += rate * kMmPerHourToMPerS * c_max * w * h * dt_;
  for (;;) {
    const std::uint64_t n = state_.rain_index;
    core::Rng size_rng({params_.seed, 0, 0, n, core::RngPurpose::DropSize});
    const double diameter =
        sample_rain_diameter_m(size_rng, rate, r.min_diameter_m, r.max_diameter_m);
    const double volume = sphere_volume_m3(diameter);
    if (state_.rain_owed_m3 < volume) break;
    state_.rain_owed_m3 -= volume;
    state_.rain_index += 1;
    core::Rng pos({params_.seed, 0, 0, n, core::RngPurpose::Emit});
    if (pos.uniform() * c_max > catch_factor(geometry, terminal_speed_m_s(diameter * 1e3))) {
      continue;  // this size class's share of the flux misses the pane
    }
    for (int t = 0; t < (maps_.emit_mask.empty() ? 1 : kMaskTries); ++t) {
      const double x = pos.uniform(0.0, w), y = pos.uniform(0.0, h);
      if (maps_.emit_mask.empty() || pos.uniform() < maps_.emit_mask.sample(x / w, y / h)) {
        add_raindrop(x, y, diameter, n);
        break;
      }
    }
  }
}

// One raindrop landing at (x, y): whole, or splashed into the drop that stays and satellites.
void Simulation::add_raindrop(double x, double y, double diameter_m, std::uint64_t index) {
  const RainGeometry geometry = rain_geometry(params_.pane, params_.wind);
  const Vec3 u = rain_relative_velocity(geometry, terminal_speed_m_s(diameter_m * 1e3));
  std::array<SplashPiece, kSplashSatellites + 1> pieces;
  int count = 1;
  pieces[0] = {0.0, 0.0, sphere_volume_m3(diameter_m)};
  if (params_.rain.splash) {
    core::Rng rng({params_.seed, 0, 0, index, core::RngPurpose::Split});
    count = splash_pieces(diameter_m, std::abs(dot(u, geometry.normal)), u.x, u.y,
                          params_.retire.min_volume_m3, rng, pieces);
  }
  // A satellite that would land past the pane's edge stays with the drop: only water on the
  // glass is simulated, and the splash conserves it.
  const double w = params_.pane.width_m, h = params_.pane.height_m;
  for (int k = 1; k < count; ++k) {
    const double sx = x + pieces[k].dx_m, sy = y + pieces[k].dy_m;
    if (sx < 0 || sx > w || sy < 0 || sy > h) {
      pieces[0].volume_m3 += pieces[k].volume_m3;
      pieces[k].volume_m3 = 0;
    }
  }
  for (int k = 0; k < count; ++k) {
    if (pieces[k].volume_m3 > 0)
      add_drop(x + pieces[k].dx_m, y + pieces[k].dy_m, pieces[k].volume_m3, 0, 0);
  }
}

// Breath figures (breath_figure.h): part of the condensing water nucleates new drops at random
// places (those landing on a drop merge into it); the rest is shared by the drops present.
void Simulation::emit_condensation() {
  const RainParams& r = params_.rain;
  condense_per_drop_m3_ = 0;
  if (r.condensation_mm_h <= 0) return;
  const double w = params_.pane.width_m, h = params_.pane.height_m;
  const CondensationSplit split =
      condensation_split(r.condensation_mm_h * kMmPerHourToMPerS, w * h, dt_, state_.drops.size(),
                         r.condensation_nucleation, r.condensation_fog);
  const double growth_m3 = split.per_drop_m3 * static_cast<double>(state_.drops.size());
  if (split.fog_m3 > 0) {
    state_.budget.emitted_m3 += film_.add_everywhere(split.fog_m3 / (w * h));
  }
  state_.condensation_owed_m3 += split.nuclei_m3;
  while (state_.condensation_owed_m3 >= r.condensation_volume_m3) {
    state_.condensation_owed_m3 -= r.condensation_volume_m3;
    core::Rng pos({params_.seed, 0, 0, state_.condensation_index++, core::RngPurpose::User});
    add_drop(pos.uniform(0.0, w), pos.uniform(0.0, h), r.condensation_volume_m3, 0, 0);
  }
  // The growth share goes to every drop now on the glass, new nuclei included, so that what
  // condenses in a step is exactly rate x area x dt.
  if (!state_.drops.empty())
    condense_per_drop_m3_ = growth_m3 / static_cast<double>(state_.drops.size());
}

}  // namespace rivulet::sim
