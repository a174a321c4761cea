/// @file friction.h
/// @brief Contact-line friction of a sliding drop, F = F0 + beta w eta U (Li et al. 2023,
/// Nat. Commun. 14:4571), integrated implicitly: the viscous part is solved backward in time and
/// the constant F0 is applied as a Coulomb-like constraint that can stop the drop but never
/// reverse it. Stable for any dt, however small the drop (its time constant m / (beta w eta)
/// is often below a substep).
#pragma once

namespace rivulet::sim {

struct Vec2 {
  double x = 0, y = 0;
};

/// The result of one implicit velocity step.
struct FrictionStep {
  Vec2 velocity_m_s;
  bool stopped = false;  ///< F0 brought the drop to rest within the step
};

/// Advances velocity v over dt for a drop of mass m under the driving force F (N, with any
/// drag already linearised into `extra_damping_kg_s` and its target folded into F), with
/// viscous damping c = beta w eta + extra_damping and kinetic hysteresis force F0 (N).
FrictionStep implicit_friction_step(Vec2 v, Vec2 force_N, double mass_kg, double damping_kg_s,
                                    double f0_N, double dt_s);

/// beta w eta, the viscous damping coefficient (kg/s) of Li et al.'s law.
double contact_line_damping_kg_s(double beta, double contact_width_m);

}  // namespace rivulet::sim
