/// @file params.h
/// @brief Every number the simulation needs, in SI units (DESIGN.md "Simulation model"). Filled
/// from a config by params_from_config (sim_config.h), or directly in tests and benchmarks.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "rivulet/core/animated.h"
#include "rivulet/sim/drops_side.h"

namespace rivulet::sim {

struct PaneParams {
  double width_m = 0.5;
  double height_m = 0.5;
  double tilt_deg = 90.0;  ///< from horizontal; 90 is a window, > 90 overhangs (drops hang)
  DropsSide drops_side = DropsSide::Far;
  double glass_thickness_m = 0.005;
  /// The pane's velocity in the camera frame (x right, y up the pane, z towards the camera), m/s:
  /// a moving car's windshield meets the rain and the air at this speed.
  std::array<double, 3> velocity_m_s{0.0, 0.0, 0.0};
};

struct TimeParams {
  double fps = 24.0;
  int substeps = 8;
  std::int64_t start_frame = 1;
  double preroll_s = 0.0;  ///< simulated before start_frame, rounded up to whole frames
};

/// Built-in procedural affinity maps (the thesis's ramps, 8 and 22.1), in 8-bit code values.
enum class AffinityGradient { None, Diagonal, Vertical, Horizontal };

struct SurfaceParams {
  double advancing_deg = 45.0;
  double receding_deg = 15.0;
  double aff = 5.0;        ///< thesis 16.3.1: affinity = aff / R
  double roughness = 0.0;  ///< kr of thesis 2.5.1: tangential force scaled by (1 - kr)
  double cell_m = 0.005;   ///< coarse affinity grid cell size (surface.cell_mm)
  int grid_cols = 0;       ///< surface.grid override; 0: from cell_m
  int grid_rows = 0;
  double neutral_code = 128;      ///< map code value R where the material's own angles apply
  double heterogeneity = 0.1;     ///< per-cell random affinity spread (relative), from the seed
  double friction_beta = 100.0;   ///< Li et al. 2023 contact-line friction coefficient
  double dynamic_ratio = 0.8;     ///< moving drop's F0 over the static Furmidge retention
  double film_m = 10e-6;          ///< film a large drop leaves (Kaneda m_max as a thickness)
  double film_texel_m = 0.5e-3;   ///< texel of the fine film (sim/film_layer.h)
  double film_bead_m = 2e-6;      ///< a film tile thinner than this everywhere beads up
  double shape_noise = 0.1;       ///< amplitude of a resting drop's pinned outline
  double shape_pinning = 0.5;     ///< share of the hysteresis band that pins a resting shape
  double merge_blend = 0.6;       ///< smooth-union width of the drops' caps (thesis 17.3)
  double trail_min_m3 = 0.05e-9;  ///< Kaneda m_min as a volume
  double trail_w2 = 0.1;          ///< Kaneda w2
  double meander = 0.3;           ///< lateral steering force over the downhill weight
  double max_radius_m = 0.0;      ///< art-direction cap: a RUNNING drop past it splits; 0: none
  double bead_fraction = 0.03;    ///< volume fraction a pearling drop sheds per pearl
  std::string affinity_map;       ///< path (loaded by the caller into SimMaps)
  std::string run_mask;           ///< path: where drops may run (sim/run_mask.h), into SimMaps
  AffinityGradient gradient = AffinityGradient::None;
  double gradient_from = 40, gradient_to = 255;  ///< code values at the start and end
};

enum class StartState { None, Scatter, Row };

struct RainParams {
  core::Animated rate_mm_h{0.0};
  std::string emit_mask;  ///< path (loaded by the caller into SimMaps)
  StartState start = StartState::None;
  int start_count = 100;
  double start_volume_min_m3 = 2e-9, start_volume_max_m3 = 10e-9;
  double min_diameter_m = 0.2e-3, max_diameter_m = 6e-3;  ///< raindrop sizes drawn
  double condensation_mm_h = 0.0;           ///< water condensing on the glass, as tiny static drops
  double condensation_volume_m3 = 0.02e-9;  ///< volume of a condensation nucleus
  double condensation_nucleation = 0.2;     ///< share of the condensing water that nucleates
  double condensation_fog = 0.0;            ///< share laid down as film (unresolved drops)
  bool splash = true;                       ///< impacts above Mundo's K = 57.7 splash
};

struct WindParams {
  core::AnimatedVec2 vector_m_s{0.0, 0.0};
  bool has_target = false;
  double target_x_m = 0, target_y_m = 0;  ///< thesis 13.4: air moves towards this point
  double target_speed_m_s = 5.0;
  std::string flow_map;       ///< path (loaded by the caller into SimMaps); channels 0,1
  double flow_scale_m_s = 5;  ///< flow map value 0..1 maps to -scale..+scale
  double drag_coefficient = 0.8;
  /// Air velocity in the camera frame (m/s): carries the rain onto the pane and, projected onto
  /// the pane (relative to pane.velocity_m_s) and scaled by boundary_factor, drags the drops.
  std::array<double, 3> air_m_s{0.0, 0.0, 0.0};
  double boundary_factor = 0.5;  ///< air speed at drop height over the free stream
};

struct EnvironmentParams {
  double humidity = 0.5;  ///< relative, 0..1
  double temperature_c = 20.0;
};

struct RetireParams {
  double lifetime_s = 0.5;          ///< thesis 21.1: time off the pane before removal
  double min_volume_m3 = 0.005e-9;  ///< smaller drops join the film
};

struct ScriptedDrop {
  double x_m = 0, y_m = 0, volume_m3 = 0, vx_m_s = 0, vy_m_s = 0;
};

struct SimParams {
  std::uint64_t seed = 7;
  TimeParams time;
  PaneParams pane;
  SurfaceParams surface;
  RainParams rain;
  WindParams wind;
  EnvironmentParams environment;
  RetireParams retire;
  std::vector<ScriptedDrop> drops;
};

}  // namespace rivulet::sim
