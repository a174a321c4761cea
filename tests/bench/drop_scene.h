/// @file drop_scene.h
/// @brief The benchmarks' frame of drops: ~10k drops on a 1 m x 0.5625 m pane
/// (0.1-20 uL, log-uniform; 55-80 degree contact angles; a fifth of them moving, stretched and
/// cornered as they run, the rest with pinned outlines), a 0.5 mm film with a trail above each
/// moving drop (about 30 % of the pane wet), affinity on a 200 x 112 surface grid, and the AOV
/// header of frame 1. Deterministic (seed 42).
#pragma once

#include <cmath>
#include <random>
#include <vector>

#include "rivulet/io/aov_header.h"
#include "rivulet/sim/contact_line.h"
#include "rivulet/sim/droplet.h"
#include "rivulet/sim/film_layer.h"
#include "rivulet/sim/surface_grid.h"

namespace rivulet::bench {

constexpr double kPaneW = 1.0, kPaneH = 0.5625;  // 16:9, 0.49 mm pixels at 2048x1152

struct DropScene {
  std::vector<sim::Droplet> drops;
  sim::SurfaceGrid grid{200, 112, kPaneW, kPaneH};
  sim::FilmLayer film{kPaneW, kPaneH, 0.5e-3};
  io::AovHeader header;

  explicit DropScene(int n) {
    std::mt19937_64 rng(42);
    std::uniform_real_distribution<double> u(0, 1);
    drops.resize(n);
    for (int k = 0; k < n; ++k) {
      sim::Droplet& d = drops[k];
      d.id = k + 1;
      d.x_m = u(rng) * kPaneW;
      d.y_m = u(rng) * kPaneH;
      d.volume_m3 = 0.1e-9 * std::pow(200.0, u(rng));  // 0.1 to 20 uL, log-uniform
      d.contact_angle_rad = (55 + 25 * u(rng)) * 3.14159265358979 / 180;
      d.moving = u(rng) < 0.2;
      d.vy_m_s = d.moving ? -0.05 * u(rng) : 0;
      const double theta = d.contact_angle_rad;
      const sim::ShapeAngles glass = sim::shape_angles(theta + 0.15, theta - 0.15, theta);
      d.shape = d.moving ? sim::running_shape(3 * glass.corner_ca * u(rng), 0, -1, glass)
                         : sim::resting_shape(sim::ContactLine{}, glass, 0.5, 0.1);
      if (d.moving)  // its trail, up to the top of the pane
        film.deposit_band(d.x_m, kPaneH, d.x_m, d.y_m, 1.5e-3, 10e-6 * u(rng), 1.0);
    }
    for (double& a : grid.affinity) a = 0.5 + 0.5 * u(rng);
    header.frame = 1;
    header.pane_width_m = kPaneW;
    header.pane_height_m = kPaneH;
    header.glass_thickness_m = 0.005;
    header.version = "bench";
  }
};

}  // namespace rivulet::bench
