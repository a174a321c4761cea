/// @file detachment.h
/// @brief Detachment of hanging drops (thesis 2.5.3): on a pane facing down (tilt > 90 deg) a
/// drop falls off when the normal part of its weight, m g |cos tilt|, beats the adhesion the
/// contact line can hold, taken as the perimeter's capillary force 2 pi a gamma sin(theta)
/// (the pendant-drop balance behind Tate's law).
#pragma once

namespace rivulet::sim {

/// Adhesion (N) a contact line of base radius a at angle theta holds against pull-off.
double adhesion_force_N(double base_radius_m, double contact_angle_rad);
/// Pull-off force (N): the weight's component normal to the pane, away from it (0 unless the
/// pane overhangs, tilt > 90 deg).
double pull_off_force_N(double mass_kg, double tilt_rad);
/// True when the drop detaches.
bool detaches(double mass_kg, double tilt_rad, double base_radius_m, double contact_angle_rad);

}  // namespace rivulet::sim
