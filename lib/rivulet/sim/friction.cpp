// Implicit contact-line friction (Li et al. 2023, F = F0 + beta w eta U).
#include "rivulet/sim/friction.h"

#include <cmath>

#include "rivulet/sim/constants.h"

namespace rivulet::sim {

double contact_line_damping_kg_s(double beta, double contact_width_m) {
  return beta * contact_width_m * kWaterViscosity_Pa_s;
}

FrictionStep implicit_friction_step(Vec2 v, Vec2 force_N, double mass_kg, double damping_kg_s,
                                    double f0_N, double dt_s) {
  // Backward Euler on m dv/dt = F - c v - F0 v/|v|: first without F0, then F0 removes up to
  // dt F0 / (m + c dt) of speed along the new direction; reaching zero means the line pinned.
  const double denom = mass_kg + damping_kg_s * dt_s;
  Vec2 w{(mass_kg * v.x + dt_s * force_N.x) / denom, (mass_kg * v.y + dt_s * force_N.y) / denom};
  const double speed = std::sqrt(w.x * w.x + w.y * w.y);
  const double loss = dt_s * f0_N / denom;
  FrictionStep step;
  if (speed <= loss) {
    step.stopped = true;
    return step;
  }
  const double s = (speed - loss) / speed;
  step.velocity_m_s = {w.x * s, w.y * s};
  return step;
}

}  // namespace rivulet::sim
