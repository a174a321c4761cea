// The run mask (run_mask.h): where sliding drops may go.
#include "rivulet/sim/run_mask.h"

namespace rivulet::sim {

bool may_run_to(const Map2D& mask, double x_m, double y_m, double width_m, double height_m) {
  if (mask.empty()) return true;
  if (!(x_m >= 0 && y_m >= 0 && x_m < width_m && y_m < height_m)) return true;
  return mask.sample(x_m / width_m, y_m / height_m) >= kRunMaskThreshold;
}

}  // namespace rivulet::sim
