/// @file water_film.h
/// @brief The water film on the glass seen as what it is (DESIGN.md "Compositing" step 4;
/// docs/comp.md "Film"): the water the drops leave behind and the condensation (the sim's film,
/// thesis 8 and 9.2, in the AOVs' `wetness` and `thickness`) is a thin layer of water of thickness
/// h on the glass. Its surface is tilted from the glass by grad h, so it is a thin water prism:
/// the glass's faces are parallel, so Snell's law at them leaves the ray's direction in the water
/// what it would be coming from air, and the tilted water-air face deviates the view by
/// (n_water - 1) grad h, towards the thicker water (the thin-prism deviation, small angles). A
/// film roughens as it thickens and breaks into beads: the light it scatters out of the view is
/// the total integrated scatter of a surface of rms roughness s, (2 pi (n_water - 1) s /
/// lambda)^2 (Bennett and Porteus 1961, in transmission), with s a fixed share of h; and it blurs
/// the view softly in proportion to its wetness. All of it goes as the film thins and dries.
/// `--film-strength` scales the deviation and the scatter (1: the physical amounts).
#pragma once

#include "rivulet/comp/pane_geometry.h"
#include "rivulet/comp/water_field.h"

namespace rivulet::comp {

/// The film thickness the AOVs' `wetness.Y` = 1 stands for (docs/aov-spec.md).
inline constexpr double kFilmWetnessThicknessM = 10e-6;
/// rms roughness of the film's surface, as a share of its thickness.
inline constexpr double kFilmRoughnessShare = 0.01;
/// Wavelength the scatter is worked out for (green).
inline constexpr double kFilmWavelengthM = 550e-9;

/// Pixels the view moves per radian of deviation at the pane, for a scene `scene_distance_m`
/// from the camera: the deviated ray meets the scene L - D beyond the pane (D: the pane's
/// distance), which the camera sees (1 - D / L) of the deviation off; D over the pane's metres
/// per pixel turns that angle into pixels.
double film_px_per_radian(const PaneGeometry& geometry, double scene_distance_m);

/// Where the film at `w` moves the view, in pixels of the frame (x right, y down): the thin-prism
/// deviation (n_water - 1) grad h times `px_per_radian`, times `strength`.
Vec2 film_shift_px(const WaterTexel& w, double px_per_radian, double strength);

/// The share of the light through the film of wetness `wetness` (0-1) that is not scattered out
/// of the view: 1 - strength (2 pi (n_water - 1) s / lambda)^2 with s = kFilmRoughnessShare h,
/// h = wetness kFilmWetnessThicknessM (0.855 for a fully wet film at strength 1); at least 0.
float film_transmittance(float wetness, double strength);

}  // namespace rivulet::comp
