// Drops traced in the pane's own frame and mapped onto a tracked window. See pinned_optics.h.
#include "rivulet/comp/optics/pinned_optics.h"

namespace rivulet::comp {

PinnedOptics::PinnedOptics(const DropOptics& inner, const Homography& to_plate)
    : inner_(inner), to_plate_(to_plate), to_virtual_(to_plate.inverse()) {}

DropSample PinnedOptics::trace(double px, double py) const {
  const Vec2 v = to_virtual_.apply(Vec2(px, py));
  DropSample s = inner_.trace(v.x, v.y);
  const Vec2 offset = s.sample_px - v;
  // Forward through the homography; a dry pixel lands exactly on itself.
  s.sample_px = offset == Vec2(0, 0) ? Vec2(px, py) : to_plate_.apply(s.sample_px);
  return s;
}

}  // namespace rivulet::comp
