/// @file splash.h
/// @brief Splashing of raindrops on the glass (Mundo, Sommerfeld & Tropea 1995, Int. J.
/// Multiphase Flow 21:151): an impact splashes when K = We^(1/2) Re^(1/4) exceeds 57.7, with
/// We = rho D u_n^2 / gamma and Re = rho D u_n / eta from the speed u_n normal to the glass.
/// A splash keeps most of the water where it hit and throws a few satellites out to between one
/// and two maximal spreading radii, r = 0.45 D We^(1/4) (Clanet, Beguin, Richard & Quere 2004,
/// JFM 517:199), fanned towards the impact's velocity along the glass; volume is conserved.
#pragma once

#include <array>

#include "rivulet/core/rng.h"

namespace rivulet::sim {

/// Mundo et al.'s splashing threshold.
constexpr double kMundoSplashK = 57.7;
/// Satellites a splash throws, and the share of the drop's volume they carry together.
constexpr int kSplashSatellites = 4;
constexpr double kSplashSatelliteShare = 0.2;

/// K = We^(1/2) Re^(1/4) of a water drop of diameter D hitting at normal speed u_n.
double mundo_k(double diameter_m, double normal_speed_m_s);

/// One piece of an impact: offset from the impact point (m, pane plane) and volume.
struct SplashPiece {
  double dx_m = 0, dy_m = 0, volume_m3 = 0;
};

/// The pieces of an impact of a drop of diameter D: one (the whole drop, at the point) below
/// the threshold or when a satellite would be smaller than `min_volume_m3`; else the drop that
/// stays and kSplashSatellites satellites. (ut_x, ut_y): the impact velocity along the glass.
/// Returns how many of `out` are filled; their volumes sum to the drop's.
int splash_pieces(double diameter_m, double normal_speed_m_s, double ut_x_m_s, double ut_y_m_s,
                  double min_volume_m3, core::Rng& rng,
                  std::array<SplashPiece, kSplashSatellites + 1>& out);

}  // namespace rivulet::sim
