/// @file meander.h
/// @brief Meandering, the thesis's Algorithm 2 (13.1, after Janosi & Horvath): of the three
/// cells below a drop, go to the wet one (case A); of several wet ones prefer straight down,
/// else the one holding more water (case B); with none wet, the largest decision factor
/// d = w1(phi, k) * affinity (case C). The choice steers the drop; it does not move it.
#pragma once

#include <array>

namespace rivulet::sim {

/// Film thickness above which a cell counts as wet (the thesis's "water present").
constexpr double kWetFilm_m = 1e-7;

/// The three cells below, k = -1, 0, +1 (index 0, 1, 2).
struct MeanderCells {
  std::array<double, 3> film_m{};                ///< water there (m', as film thickness)
  std::array<double, 3> affinity{};              ///< affinity there
  std::array<bool, 3> exists{true, true, true};  ///< false beyond the pane's side edges
};

/// w1(phi, k): 1 straight down; sideways 1 - 0.025 sin(phi), the thesis's 1.95 / 2.0 at 90
/// degrees (table 4), equal on a horizontal pane.
double meander_w1(double tilt_rad, int k);

/// Which way to go: -1 (down-left), 0 (down), +1 (down-right).
int choose_meander(const MeanderCells& cells, double tilt_rad);

}  // namespace rivulet::sim
