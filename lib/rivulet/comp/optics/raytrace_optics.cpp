// Ray tracing through the glass slab and the droplet mesh (thesis 17.2 method 2). See
// raytrace_optics.h.
#include "rivulet/comp/optics/raytrace_optics.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "rivulet/comp/optics/optics.h"

namespace rivulet::comp {

namespace {

const Vec3 kFaceNormal(0, 0, 1);
constexpr double kEpsilonM = 1e-7;
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kReachMarginM = 1e-6;

// Where a path through the water ends.
struct PathEnd {
  bool escaped = false;  ///< reached the scene side (else: lost to the camera side / bounces)
  Vec3 position{0, 0, 0}, direction{0, 0, 0};
  double throughput = 1;
  double first_reflectance = -1;  ///< Fresnel reflectance at the first air-water surface
  Vec3 first_reflected{0, 0, 0};
  bool first_in_water = false;  ///< the first reflection happened inside water
  bool crossed_water = false;
};

}  // namespace

RaytraceOptics::RaytraceOptics(const OpticsContext& context,
                               std::shared_ptr<const DropletMesh> mesh, int max_bounces)
    : context_(context),
      mesh_(std::move(mesh)),
      max_bounces_(max_bounces),
      analytic_(context),
      light_(context.settings.light_dir.normalized()) {
  for (float h : context.water.thickness_m) tallest_m_ = std::max(tallest_m_, double(h));
}

double RaytraceOptics::reach(const Vec3& from, const Vec3& dir, double low_z, double high_z) {
  // Where the ray leaves the slab low_z <= z <= high_z that holds the glass face and the mesh.
  if (dir.z > 0) return std::isfinite(high_z) ? std::max(0.0, (high_z - from.z) / dir.z) : kInf;
  if (dir.z < 0) return std::isfinite(low_z) ? std::max(0.0, (from.z - low_z) / -dir.z) : kInf;
  return kInf;
}

bool RaytraceOptics::may_meet_water(const Vec3& from, const Vec3& dir) const {
  // Where the ray is over the water's whole height: its start, middle and end on the pane.
  const double s = tallest_m_ / std::abs(dir.z);
  for (const double k : {0.0, 0.5, 1.0}) {
    const Vec3 p = from + dir * (s * k);
    if (context_.water.sample(p.x, p.y).coverage > 0) return true;
  }
  return false;
}

DropSample RaytraceOptics::trace(double px, double py) const {
  return context_.geometry.glass().side == sim::DropsSide::Far ? trace_far(px, py)
                                                               : trace_near(px, py);
}

// Far side: camera -> glass (z = 0 .. -t) -> water/air below z = -t -> scene. A ray turning
// back up to the glass is lost to the camera side (it shows the environment).
DropSample RaytraceOptics::trace_far(double px, double py) const {
  const PaneGeometry& g = context_.geometry;
  const double t = g.glass().thickness_m, face = -t;
  const double below = mesh_->lowest_z() - kReachMarginM;  // no water beyond
  const auto [cam, d0, p0] = camera_ray(g, px, py);
  const Vec3 d1 = *refract(d0, kFaceNormal, kIorAir, kIorGlass);
  const Vec3 p1 = p0 + d1 * (t / -d1.z);
  const WaterTexel w = context_.water.sample(p1.x, p1.y);
  DropSample out;
  out.sample_px = Vec2(px, py);
  out.water = w;
  const WaterTexel cur = w;
  // A ray leaving dry glass that passes over no water within the drops' height meets none.
  if (!(cur.coverage > 0) && !may_meet_water(p1, d0)) return out;
  // Trails-only pixels: the mesh holds only the current frame's drops.
  if (cur.coverage > 0 && cur.trail >= 0.999f) return analytic_.trace(px, py);

  // Which medium does the ray enter below the glass? The AOV says where water is likely; the
  // mesh decides (the first surface seen from inside water faces along the ray).
  PathEnd end;
  Vec3 pos = p1, dir{0, 0, 0};
  bool in_water = false;
  std::optional<MeshHit> first_hit;  // the water's far surface, when the ray starts in water
  const auto dw = refract(d1, kFaceNormal, kIorGlass, kIorWater);
  if (cur.coverage > 0 && dw) {
    const auto hit = mesh_->intersect(p1, *dw, kEpsilonM, reach(p1, *dw, below, face));
    if (hit && hit->normal.dot(*dw) > 0) {
      first_hit = hit;
      in_water = true;
      dir = *dw;
      end.throughput = (1 - fresnel_reflectance(d1, kFaceNormal, kIorGlass, kIorWater)) /
                       (1 - fresnel_reflectance(d1, kFaceNormal, kIorGlass, kIorAir));
      end.crossed_water = true;
    }
  }
  if (!in_water) dir = d0;  // glass -> air leaves parallel to the camera ray
  end.escaped = false;
  for (int bounce = 0; bounce <= max_bounces_; ++bounce) {
    const auto hit = bounce == 0 && first_hit
                         ? first_hit
                         : mesh_->intersect(pos, dir, kEpsilonM, reach(pos, dir, below, face));
    if (!hit) {
      if (dir.z > 0 || in_water) break;  // back into the glass, or lost inside water
      end.escaped = true;
      break;
    }
    const Vec3 p = pos + dir * hit->distance;
    const Vec3& n = hit->normal;
    const double n1 = in_water ? kIorWater : kIorAir, n2 = in_water ? kIorAir : kIorWater;
    const double f = fresnel_reflectance(dir, n, n1, n2);
    if (end.first_reflectance < 0) {
      end.first_reflectance = f;
      end.first_reflected = reflect(dir, n);
      end.first_in_water = in_water;
    }
    end.crossed_water = true;
    const auto refracted = refract(dir, n, n1, n2);
    if (!refracted) {
      dir = reflect(dir, n);  // total internal reflection: stay in the water
    } else {
      end.throughput *= 1 - f;
      dir = *refracted;
      in_water = !in_water;
    }
    pos = p;
  }
  if (!end.crossed_water) return out;  // the mesh saw no water here: clean glass
  out.wet = true;
  out.thickness_m = w.thickness_m;
  if (end.first_reflectance >= 0) {
    out.reflectance = static_cast<float>(end.first_reflectance);
    out.reflected =
        end.first_in_water ? leave_towards_camera(end.first_reflected) : end.first_reflected;
    out.highlight = specular_highlight(end.first_reflected, light_, context_.settings.shininess,
                                       end.first_reflectance);
  }
  if (!end.escaped) {
    out.transmittance = 0;
    out.reflectance = 1;
    return out;
  }
  out.transmittance = static_cast<float>(end.throughput);
  const double z_scene = cam.z - context_.scene_distance_m(px, py);
  out.sample_px += scene_hit_px(g, pos, dir, z_scene) - scene_hit_px(g, p1, d0, z_scene);
  return out;
}

// Near side: camera -> water/air above z = 0 -> glass (z = 0 .. -t) -> scene.
DropSample RaytraceOptics::trace_near(double px, double py) const {
  const PaneGeometry& g = context_.geometry;
  const double t = g.glass().thickness_m;
  const auto [cam, d0, p0] = camera_ray(g, px, py);
  const WaterTexel w = context_.water.sample(p0.x, p0.y);
  DropSample out;
  out.sample_px = Vec2(px, py);
  out.water = w;
  if (w.coverage > 0 && w.trail >= 0.999f) return analytic_.trace(px, py);
  if (!(w.coverage > 0) && !may_meet_water(p0, -d0)) return out;
  const double above = mesh_->highest_z() + kReachMarginM;  // no water beyond
  Vec3 pos = cam, dir = d0;
  bool in_water = false, crossed = false, reached_glass = false;
  double throughput = 1, first_r = -1;
  Vec3 first_reflected{0, 0, 0};
  for (int bounce = 0; bounce <= max_bounces_; ++bounce) {
    // Down, the ray ends at the glass (z = 0); up, where it leaves the mesh.
    const double t_limit = reach(pos, dir, 0, above);
    const auto hit = mesh_->intersect(pos, dir, kEpsilonM, t_limit);
    if (!hit) {
      if (dir.z < 0) {
        pos = pos + dir * t_limit;
        reached_glass = true;
      }
      break;
    }
    const Vec3 p = pos + dir * hit->distance;
    const Vec3& n = hit->normal;
    const double n1 = in_water ? kIorWater : kIorAir, n2 = in_water ? kIorAir : kIorWater;
    const double f = fresnel_reflectance(dir, n, n1, n2);
    if (first_r < 0) {
      first_r = f;
      first_reflected = reflect(dir, n);
    }
    crossed = true;
    const auto refracted = refract(dir, n, n1, n2);
    if (!refracted) {
      dir = reflect(dir, n);
    } else {
      throughput *= 1 - f;
      dir = *refracted;
      in_water = !in_water;
    }
    pos = p;
  }
  if (!crossed) return out;
  out.wet = true;
  out.thickness_m = w.thickness_m;
  out.reflectance = static_cast<float>(std::max(0.0, first_r));
  out.reflected = first_reflected;
  out.highlight =
      specular_highlight(first_reflected, light_, context_.settings.shininess, out.reflectance);
  const double n_top = in_water ? kIorWater : kIorAir;
  const auto dg = reached_glass ? refract(dir, kFaceNormal, n_top, kIorGlass) : std::nullopt;
  const auto d2 = dg ? refract(*dg, kFaceNormal, kIorGlass, kIorAir) : std::nullopt;
  if (!d2) {
    out.transmittance = 0;
    out.reflectance = 1;
    return out;
  }
  const Vec3 p1 = pos + *dg * (t / -dg->z);
  const Vec3 d1 = *refract(d0, kFaceNormal, kIorAir, kIorGlass);
  const Vec3 p1_dry = p0 + d1 * (t / -d1.z);
  throughput *= (1 - fresnel_reflectance(dir, kFaceNormal, n_top, kIorGlass)) /
                (1 - fresnel_reflectance(d0, kFaceNormal, kIorAir, kIorGlass));
  out.transmittance = static_cast<float>(throughput);
  const double z_scene = cam.z - context_.scene_distance_m(px, py);
  out.sample_px += scene_hit_px(g, p1, *d2, z_scene) - scene_hit_px(g, p1_dry, d0, z_scene);
  return out;
}

}  // namespace rivulet::comp
