// Analytic refraction through the glass slab and the water layer (thesis 17.5-17.6). See
// refract_optics.h.
#include "rivulet/comp/optics/refract_optics.h"

#include <cmath>

#include "rivulet/comp/optics/optics.h"

namespace rivulet::comp {

namespace {

const Vec3 kFaceNormal(0, 0, 1);

}  // namespace

RefractOptics::RefractOptics(const OpticsContext& context)
    : context_(context), light_(context.settings.light_dir.normalized()) {}

DropSample RefractOptics::trace(double px, double py) const {
  return context_.geometry.glass().side == sim::DropsSide::Far ? trace_far(px, py)
                                                               : trace_near(px, py);
}

DropSample RefractOptics::trace_far(double px, double py) const {
  const PaneGeometry& g = context_.geometry;
  const double t = g.glass().thickness_m;
  DropSample out;
  out.sample_px = Vec2(px, py);
  const auto [cam, d0, p0] = camera_ray(g, px, py);
  const Vec3 d1 = *refract(d0, kFaceNormal, kIorAir, kIorGlass);
  const Vec3 p1 = p0 + d1 * (t / -d1.z);
  const WaterTexel w = context_.water.sample(p1.x, p1.y);
  out.water = w;
  if (!(w.coverage > 0)) return out;
  out.wet = true;
  out.thickness_m = w.thickness_m;
  const Vec3 n(w.nx, w.ny, w.nz);
  const auto dw = refract(d1, kFaceNormal, kIorGlass, kIorWater);
  const Vec3 p2 = p1 + *dw * (w.thickness_m / -dw->z);
  const double r_exit = fresnel_reflectance(*dw, n, kIorWater, kIorAir);
  const double t_rel = (1 - fresnel_reflectance(d1, kFaceNormal, kIorGlass, kIorWater)) *
                       (1 - r_exit) /
                       (1 - fresnel_reflectance(d1, kFaceNormal, kIorGlass, kIorAir));
  out.reflectance = static_cast<float>(r_exit);
  out.reflected = leave_towards_camera(reflect(*dw, n));
  out.highlight = specular_highlight(reflect(*dw, n), light_, context_.settings.shininess, r_exit);
  const auto d2 = refract(*dw, n, kIorWater, kIorAir);
  if (!d2 || d2->z >= -1e-6) {
    out.transmittance = 0;
    out.reflectance = 1;
    return out;
  }
  out.transmittance = static_cast<float>(t_rel);
  const double z_scene = cam.z - context_.scene_distance_m(px, py);
  const Vec2 dry = scene_hit_px(g, p1, d0, z_scene);
  Vec2 wet = scene_hit_px(g, p2, *d2, z_scene);
  if (context_.settings.depth) {  // one fixed-point step: the depth where the ray lands
    const Vec2 s = out.sample_px + (wet - dry);
    const double z2 = cam.z - context_.scene_distance_m(s.x, s.y);
    wet = scene_hit_px(g, p2, *d2, z2) - scene_hit_px(g, p1, d0, z2) + dry;
  }
  out.sample_px += wet - dry;
  return out;
}

DropSample RefractOptics::trace_near(double px, double py) const {
  const PaneGeometry& g = context_.geometry;
  const double t = g.glass().thickness_m;
  DropSample out;
  out.sample_px = Vec2(px, py);
  const auto [cam, d0, p0] = camera_ray(g, px, py);
  const WaterTexel w = context_.water.sample(p0.x, p0.y);
  out.water = w;
  if (!(w.coverage > 0)) return out;
  out.wet = true;
  out.thickness_m = w.thickness_m;
  const Vec3 n(w.nx, w.ny, w.nz);
  const double r_entry = fresnel_reflectance(d0, n, kIorAir, kIorWater);
  out.reflectance = static_cast<float>(r_entry);
  out.reflected = reflect(d0, n);
  out.highlight = specular_highlight(out.reflected, light_, context_.settings.shininess, r_entry);
  const auto dw = refract(d0, n, kIorAir, kIorWater);
  if (!dw || dw->z >= -1e-6) {
    out.transmittance = 0;
    out.reflectance = 1;
    return out;
  }
  const Vec3 pe(p0.x, p0.y, w.thickness_m);
  const Vec3 pg = pe + *dw * (w.thickness_m / -dw->z);
  const Vec3 dg = *refract(*dw, kFaceNormal, kIorWater, kIorGlass);
  const Vec3 p1 = pg + dg * (t / -dg.z);
  const auto d2 = refract(dg, kFaceNormal, kIorGlass, kIorAir);
  const Vec3 d1 = *refract(d0, kFaceNormal, kIorAir, kIorGlass);
  const Vec3 p1_dry = p0 + d1 * (t / -d1.z);
  if (!d2) {
    out.transmittance = 0;
    out.reflectance = 1;
    return out;
  }
  out.transmittance = static_cast<float>(
      (1 - r_entry) * (1 - fresnel_reflectance(*dw, kFaceNormal, kIorWater, kIorGlass)) *
      (1 - fresnel_reflectance(dg, kFaceNormal, kIorGlass, kIorAir)) /
      ((1 - fresnel_reflectance(d0, kFaceNormal, kIorAir, kIorGlass)) *
       (1 - fresnel_reflectance(d1, kFaceNormal, kIorGlass, kIorAir))));
  const double z_scene = cam.z - context_.scene_distance_m(px, py);
  const Vec2 dry = scene_hit_px(g, p1_dry, d0, z_scene);
  const Vec2 wet = scene_hit_px(g, p1, *d2, z_scene);
  out.sample_px += wet - dry;
  return out;
}

}  // namespace rivulet::comp
