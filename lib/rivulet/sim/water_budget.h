/// @file water_budget.h
/// @brief The water counters booked from the start of the simulation (DESIGN.md): emitted =
/// in drops + in film + evaporated + removed (left the pane or fell off), at every frame.
#pragma once

#include <cstdint>

namespace rivulet::sim {

struct WaterBudget {
  std::uint64_t emitted_count = 0;  ///< drops emitted (rain, condensation, start, scripted)
  double emitted_m3 = 0;
  double evaporated_m3 = 0;
  double removed_m3 = 0;  ///< left the pane after their lifetime, or detached and fell
};

}  // namespace rivulet::sim
