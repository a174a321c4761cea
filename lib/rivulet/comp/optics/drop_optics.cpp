// The one place the analytic modes are made. See drop_optics.h.
#include "rivulet/comp/optics/drop_optics.h"

#include <cmath>

#include <fmt/format.h>

#include "rivulet/comp/optics/distort_optics.h"
#include "rivulet/comp/optics/optics.h"
#include "rivulet/comp/optics/refract_optics.h"
#include "rivulet/core/error.h"

namespace rivulet::comp {

CompMode parse_comp_mode(const std::string& text) {
  if (text == "distort") return CompMode::Distort;
  if (text == "refract") return CompMode::Refract;
  if (text == "raytrace") return CompMode::Raytrace;
  throw ValueError(fmt::format("--mode '{}' is not one of: distort, refract, raytrace", text));
}

CameraRay camera_ray(const PaneGeometry& g, double px, double py) {
  CameraRay r;
  r.camera = g.camera_position();
  r.direction = g.ray_direction(px, py);
  r.on_near_face = r.camera + r.direction * (r.camera.z / -r.direction.z);
  return r;
}

Vec2 scene_hit_px(const PaneGeometry& g, const Vec3& p, const Vec3& d, double z_scene) {
  return g.project(p + d * ((z_scene - p.z) / d.z));
}

float specular_highlight(const Vec3& reflected, const Vec3& light, double shininess,
                         double fresnel) {
  const double c = reflected.dot(light);
  // Below c^shininess = 1e-6 the highlight is nothing; skip the pow.
  if (!(c > 0) || (1.0 - c) * shininess > 14.0) return 0.0f;
  return static_cast<float>(fresnel * std::pow(c, shininess));
}

Vec3 leave_towards_camera(const Vec3& reflected_in_water) {
  const auto out = refract(reflected_in_water, Vec3(0, 0, 1), kIorWater, kIorAir);
  return out ? *out : reflected_in_water;
}

std::unique_ptr<DropOptics> make_drop_optics(CompMode mode, const OpticsContext& context) {
  switch (mode) {
    case CompMode::Distort:
      return std::make_unique<DistortOptics>(context);
    case CompMode::Refract:
      return std::make_unique<RefractOptics>(context);
    case CompMode::Raytrace:
      break;
  }
  throw ValueError("--mode raytrace needs the droplets level set of the sim (--vdb)");
}

}  // namespace rivulet::comp
