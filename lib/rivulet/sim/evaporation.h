/// @file evaporation.h
/// @brief Diffusion-limited evaporation of sessile drops and of the film (Hu & Larson 2002,
/// J. Phys. Chem. B 106:1334): dm/dt = -pi a D (1 - H) c_v (0.27 theta^2 + 1.30), with the
/// vapour diffusivity D(T) and saturated vapour density c_v(T) from the temperature.
#pragma once

namespace rivulet::sim {

/// Saturation vapour pressure of water (Pa) at T (C): Buck 1996.
double saturation_vapour_pressure_Pa(double temperature_c);
/// Saturated vapour density c_v (kg/m^3) at T (C), ideal gas.
double saturated_vapour_density_kg_m3(double temperature_c);
/// Diffusivity of water vapour in air (m^2/s) at T (C): 2.5e-5 (T/293.15)^1.75.
double vapour_diffusivity_m2_s(double temperature_c);

/// D (1 - H) c_v (kg/(m s)): the environment's part of Hu & Larson's law.
double evaporation_drive_kg_m_s(double humidity, double temperature_c);
/// Hu & Larson's shape factor 0.27 theta^2 + 1.30.
double hu_larson_shape(double contact_angle_rad);
/// Mass loss rate (kg/s, positive) of a drop with base radius a.
double drop_evaporation_kg_s(double base_radius_m, double contact_angle_rad, double drive);
/// Mass loss per area (kg/(m^2 s)) of a flat film: Hu & Larson at theta -> 0 for a wet patch
/// of the capillary length's radius (the scale of trails), 1.30 D (1 - H) c_v / l_c.
double film_evaporation_kg_m2_s(double drive);

}  // namespace rivulet::sim
