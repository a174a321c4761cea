/// @file refract_optics.h
/// @brief `--mode refract`: Snell's law per pixel through the glass slab (n = 1.52) and the
/// water (n = 1.333) whose surface normal and thickness the AOVs give, to where the ray meets
/// the scene (thesis 17.5-17.6, done physically: no ior/4 fudge). A far-side drop is a small
/// converging lens, so the image through it comes out small and inverted. Dark rims come from
/// Fresnel losses and total internal reflection at the steep drop edges.
#pragma once

#include "rivulet/comp/optics/drop_optics.h"

namespace rivulet::comp {

class RefractOptics : public DropOptics {
 public:
  explicit RefractOptics(const OpticsContext& context);
  DropSample trace(double px, double py) const override;

 private:
  DropSample trace_far(double px, double py) const;
  DropSample trace_near(double px, double py) const;
  OpticsContext context_;
  Vec3 light_;
};

}  // namespace rivulet::comp
