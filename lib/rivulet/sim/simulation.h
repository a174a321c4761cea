/// @file simulation.h
/// @brief The droplet simulation (DESIGN.md "Simulation model"): state, and the fixed-order
/// substep that applies the rules (emit, surface lookup, forces and pinning, meander,
/// integration, deposit and pick-up, evaporation, merge, split and bead, retire). Per-drop
/// work runs in parallel (TBB) where drops are independent; everything that touches shared
/// state runs in index order, so results are bit-identical for any thread count.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "rivulet/sim/droplet.h"
#include "rivulet/sim/film_layer.h"
#include "rivulet/sim/map2d.h"
#include "rivulet/sim/merge.h"
#include "rivulet/sim/params.h"
#include "rivulet/sim/remaining_mass.h"
#include "rivulet/sim/surface_grid.h"
#include "rivulet/sim/surface_props.h"
#include "rivulet/sim/water_budget.h"

namespace rivulet::sim {

/// Maps given to the simulation as plain arrays (loaded by the caller, e.g. io::load_map).
struct SimMaps {
  Map2D affinity;   ///< first channel as the 8-bit code value R (value x 255)
  Map2D emit_mask;  ///< first channel 0..1: probability that rain lands there
  Map2D flow;       ///< channels 0, 1 in 0..1: wind (2 v - 1) * wind.flow_scale_m_s
  Map2D run_mask;   ///< first channel: 1 where drops may run, 0 a barrier (sim/run_mask.h)
};

/// Everything that evolves: what a checkpoint holds.
struct SimState {
  std::int64_t frame = 0;  ///< the last completed frame
  std::uint64_t next_id = 1;
  double rain_owed_m3 = 0, condensation_owed_m3 = 0;
  std::uint64_t rain_index = 0, condensation_index = 0;
  WaterBudget budget;
  std::vector<Droplet> drops;
  /// The fine film (filled by snapshot()): its texel grid and its stored tiles in tile order.
  int film_cols = 0, film_rows = 0;
  std::vector<std::int32_t> film_tiles;       ///< tile column, tile row of each stored tile
  std::vector<FilmLayer::Units> film_texels;  ///< FilmLayer::kTileTexels per stored tile
};

/// Per-frame figures (the --json summary).
struct FrameStats {
  std::int64_t frame = 0;
  std::size_t drops = 0, moving = 0;
  double drops_m3 = 0, film_m3 = 0, coverage = 0;
  WaterBudget budget;
};

class Simulation {
 public:
  explicit Simulation(SimParams params, SimMaps maps = {});

  const std::vector<Droplet>& drops() const { return state_.drops; }
  /// The coarse grid: the surface's affinity per cell (its film is unused, see film()).
  const SurfaceGrid& grid() const { return grid_; }
  /// The water film at pixel resolution.
  const FilmLayer& film() const { return film_; }
  const SimParams& params() const { return params_; }
  const WaterBudget& budget() const { return state_.budget; }
  /// A copy of the whole evolving state (drops, counters, film) for a checkpoint.
  SimState snapshot() const;
  /// The last completed frame (start_frame - preroll frames - 1 before any step).
  std::int64_t frame() const { return state_.frame; }
  /// The first frame simulated (start_frame minus the preroll frames).
  std::int64_t first_simulated_frame() const;
  double dt_s() const { return dt_; }

  /// Simulates one frame (substeps substeps), then the film's evaporation over the frame.
  void step_frame();
  /// Steps until frame() == frame (no-op when already there; frames never go back).
  void advance_to(std::int64_t frame);

  FrameStats stats() const;
  /// Base radius (m) the drop has where it is (a cap, flattened into a puddle when large).
  double base_radius_m(const Droplet& d) const;
  /// Puddle height (m) of glass of contact angle theta on this pane (0: the pane does not press
  /// water onto itself, tilt >= 90 deg).
  double puddle_height_m(double contact_angle_rad) const;

  /// Replaces the state (from a checkpoint); throws ValueError if its grid does not match.
  void restore(SimState state);

 private:
  void emit_initial();
  void emit(double frame_time);
  void emit_rain(double frame_time);
  void emit_condensation();
  Droplet new_drop(double x, double y, double volume_m3, double vx, double vy);
  void add_drop(double x, double y, double volume_m3, double vx, double vy);
  void add_raindrop(double x, double y, double diameter_m, std::uint64_t index);
  void substep(std::int64_t frame, int s);
  void update_drops(std::size_t begin, std::size_t end, double frame_time);
  bool wet_path(std::size_t i);
  double rivulet_section_m2(const Droplet& d, const SurfaceProps& p, double width_m,
                            double feed_length_m) const;
  void update_shape(Droplet& d, const SurfaceProps& p, double a, double speed);
  void bead_film();
  void shed(std::size_t i, bool rivulet);
  void decide_heading(Droplet& d, double radius_m);
  double radius_of(double volume_m3, const SurfaceProps& p) const;
  void settle(std::size_t i);
  void merge_and_compact();
  void evaporate_film(double dt);
  bool on_pane(double x, double y) const {
    return x >= 0 && y >= 0 && x < params_.pane.width_m && y < params_.pane.height_m;
  }

  SimParams params_;
  SimMaps maps_;
  SurfaceGrid grid_;
  FilmLayer film_;
  SurfaceField field_;
  KanedaParams kaneda_;
  MergeGrid merger_;
  SimState state_;

  double dt_ = 0;
  double g_tangential_ = 0, tilt_rad_ = 0, sin_tilt_ = 0, evap_drive_ = 0, max_radius_m_ = 0;
  double puddle_scale_m_ = 0;  ///< puddle height over sin(theta/2); 0: none
  double max_steer_rad_ = 0;   ///< meander fan half-width, atan(surface.meander)
  double air_pane_x_m_s_ = 0, air_pane_y_m_s_ = 0;  ///< wind.air_m_s on the pane, in-pane
  double condense_per_drop_m3_ = 0;                 ///< this substep's condensation per drop
  int substep_ = 0;
  bool wind_active_ = false;
  std::int64_t preroll_frames_ = 0;

  // per-substep scratch, one entry per drop (reused; no allocation once warm)
  std::vector<double> radius_, x_prev_, y_prev_, evap_;
  std::vector<std::uint8_t> flags_, alive_, active_;
  std::vector<Droplet> spawned_;
  std::vector<std::size_t> thin_tiles_;  ///< film tiles thin enough to bead (evaporate_film)
};

}  // namespace rivulet::sim
