/// @file raytrace_optics.h
/// @brief `--mode raytrace`: camera rays through the exact glass slab (both faces) and the
/// Embree mesh of the `droplets` level set, with Snell refraction, Fresnel losses, total
/// internal reflection and a bounded number of bounces (the thesis's method 2, 17.2, done with a
/// real ray tracer). The reference the analytic modes are checked against. Pixels where only
/// trails (earlier frames' water) lie are shaded analytically, as in refract mode.
#pragma once

#include <memory>

#include "rivulet/comp/optics/droplet_mesh.h"
#include "rivulet/comp/optics/refract_optics.h"

namespace rivulet::comp {

class RaytraceOptics : public DropOptics {
 public:
  RaytraceOptics(const OpticsContext& context, std::shared_ptr<const DropletMesh> mesh,
                 int max_bounces = 8);
  DropSample trace(double px, double py) const override;

 private:
  DropSample trace_far(double px, double py) const;
  DropSample trace_near(double px, double py) const;
  /// False when a ray from `from` along `dir` (either way through the layer of water on the
  /// pane) passes over dry glass for the whole height of the tallest drop: it can meet no water.
  bool may_meet_water(const Vec3& from, const Vec3& dir) const;
  /// How far a ray from `from` along `dir` stays in the slab low_z <= z <= high_z (infinite
  /// bounds allowed): the mesh lies inside it, so a ray past it meets no more water.
  static double reach(const Vec3& from, const Vec3& dir, double low_z, double high_z);

  OpticsContext context_;
  std::shared_ptr<const DropletMesh> mesh_;
  int max_bounces_;
  RefractOptics analytic_;
  Vec3 light_;
  double tallest_m_ = 0;  ///< the thickest water on the pane
};

}  // namespace rivulet::comp
