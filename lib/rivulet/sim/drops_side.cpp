// The drops' side of the glass by name (DESIGN.md "Units and coordinates").
#include "rivulet/sim/drops_side.h"

#include "rivulet/core/error.h"

namespace rivulet::sim {

const char* drops_side_name(DropsSide side) {
  return side == DropsSide::Near ? "near" : "far";
}

DropsSide parse_drops_side(const std::string& text) {
  if (text == "far") return DropsSide::Far;
  if (text == "near") return DropsSide::Near;
  throw ValueError("drops side '" + text + "' is not one of: far, near");
}

}  // namespace rivulet::sim
