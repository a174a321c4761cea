/// @file remaining_mass.h
/// @brief The water a sliding drop leaves in each cell it crosses: Kaneda, Kagawa & Yamashita's
/// remaining mass, thesis 9.2, with f the local affinity factor:
///   m' = m                              if m < f m_min
///   m' = w2 f (m - f m_min) + f m_min   if f m_min <= m <= f m_min + (m_max - m_min) / w2
///   m' = f m_max                        otherwise,
/// never more than m. Applied per cell crossed, never per substep.
#pragma once

namespace rivulet::sim {

struct KanedaParams {
  double m_min_kg = 0;
  double m_max_kg = 0;
  double w2 = 0.1;
};

/// Remaining mass m' (kg) left by a drop of mass m (kg) on a cell of affinity factor f.
double remaining_mass_kg(double mass_kg, double affinity_factor, const KanedaParams& p);

}  // namespace rivulet::sim
