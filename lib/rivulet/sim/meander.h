/// @file meander.h
/// @brief Meandering, the thesis's Algorithm 2 (13.1, after Janosi & Horvath) at the data's
/// resolution: a running drop weighs a fan of headings around its direction of motion, within
/// +-atan(surface.meander) of it, by what lies one contact diameter ahead along each (the film
/// of the grid cell there, the affinity of the texel there): the one wet heading (case A); of
/// several wet ones the straightest if it is wet, else the one holding more water (case B);
/// with none wet, the largest decision factor w1(phi, delta) * affinity (case C). The fan is
/// shifted by a seeded fraction of its spacing at each decision, so headings take continuous
/// values rather than three; the choice steers the drop, it does not move it.
#pragma once

#include <array>

namespace rivulet::sim {

/// Film thickness above which a place counts as wet (the thesis's "water present").
constexpr double kWetFilm_m = 1e-7;
/// Headings weighed at each decision.
constexpr int kMeanderHeadings = 5;

/// What lies ahead along one heading.
struct MeanderProbe {
  double offset_rad = 0;  ///< heading relative to the direction of motion (+: to its left)
  double film_m = 0;      ///< water there (m', as film thickness)
  double affinity = 0;    ///< affinity there
  bool exists = true;     ///< false beyond the pane's edges
};
using MeanderFan = std::array<MeanderProbe, kMeanderHeadings>;

/// The fan's offsets: kMeanderHeadings evenly over [-max, max], all shifted by `jitter` (in
/// -0.5..0.5) of their spacing.
std::array<double, kMeanderHeadings> meander_offsets_rad(double max_offset_rad, double jitter);

/// w1(phi, delta): 1 straight ahead, falling linearly to 1 - 0.025 sin(phi) at the fan's edge
/// (the thesis's 1.95 / 2.0 sideways at 90 degrees, table 4); equal on a horizontal pane.
double meander_w1(double tilt_rad, double offset_rad, double max_offset_rad);

/// Index of the heading to take (cases A, B, C).
int choose_heading(const MeanderFan& fan, double tilt_rad, double max_offset_rad);

}  // namespace rivulet::sim
