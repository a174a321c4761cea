/// @file drops_side.h
/// @brief Which face of the glass carries the water (DESIGN.md "Units and coordinates",
/// `pane.drops_side`): the one enum for the simulation, the AOVs and VDBs it writes
/// (`rivulet/dropsSide`) and the compositor, with its one name/parse pair.
#pragma once

#include <string>

namespace rivulet::sim {

/// `Far`: caps on z <= -thickness, hanging away from the camera (rain outside a window seen from
/// inside); `Near`: caps on z >= 0 (condensation, a car window filmed from outside).
enum class DropsSide { Far, Near };

/// "far" or "near".
const char* drops_side_name(DropsSide side);

/// "far" or "near"; throws ValueError "drops side 'x' is not one of: far, near" otherwise.
DropsSide parse_drops_side(const std::string& text);

}  // namespace rivulet::sim
