// The drops on the glass (on_pane.h): those whose centre is on the pane.
#include "rivulet/sim/on_pane.h"

#include <algorithm>
#include <iterator>

namespace rivulet::sim {

std::vector<Droplet> drops_on_pane(const std::vector<Droplet>& drops, double width_m,
                                   double height_m) {
  std::vector<Droplet> on;
  on.reserve(drops.size());
  std::copy_if(drops.begin(), drops.end(), std::back_inserter(on),
               [&](const Droplet& d) { return on_pane(d.x_m, d.y_m, width_m, height_m); });
  return on;
}

}  // namespace rivulet::sim
