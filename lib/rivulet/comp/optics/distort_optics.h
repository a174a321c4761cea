/// @file distort_optics.h
/// @brief `--mode distort`: the thesis's method 1 (17.2-17.4, the DistortDrop shader): the plate
/// lookup is moved by a lens-like offset from the water field plus fBm noise, both stronger where
/// the water is thicker (s + fbm * field / 1.85). The lens term is the small-angle deviation of a
/// thin water prism, (n_water - 1) * grad h, turned into pixels at the pane distance, with the
/// sign of refract mode (inverting); no glass slab, no scene geometry. Cheap; for many tiny drops.
#pragma once

#include "rivulet/comp/optics/drop_optics.h"

namespace rivulet::comp {

class DistortOptics : public DropOptics {
 public:
  explicit DistortOptics(const OpticsContext& context);
  DropSample trace(double px, double py) const override;

 private:
  OpticsContext context_;
  double px_per_radian_;
};

}  // namespace rivulet::comp
