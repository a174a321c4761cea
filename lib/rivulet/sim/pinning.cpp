// Furmidge retention (Furmidge 1962; k = pi/4, DESIGN.md "Simulation model") for the thesis's
// critical masses.
#include "rivulet/sim/pinning.h"

#include <cmath>

#include "rivulet/sim/constants.h"

namespace rivulet::sim {

double furmidge_retention_N(double contact_width_m, double receding_rad, double advancing_rad) {
  return kFurmidgeK * contact_width_m * kWaterSurfaceTension_N_m *
         (std::cos(receding_rad) - std::cos(advancing_rad));
}

}  // namespace rivulet::sim
