/// @file drop_optics.h
/// @brief What a camera ray through one pixel sees through the wet glass: where it meets the
/// scene (as a plate pixel coordinate), how much light gets through relative to clean glass, and
/// how much it reflects (DESIGN.md "Compositing" steps 5-6). One implementation per --mode
/// (distort, refract, raytrace), made in one place by make_drop_optics.
///
/// Offsets are relative to clean glass: the plate was shot through (or without) the clean pane,
/// so a dry pixel sees exactly its own plate pixel.
#pragma once

#include <functional>
#include <memory>
#include <string>

#include "rivulet/comp/pane_geometry.h"
#include "rivulet/comp/water_field.h"

namespace rivulet::comp {

enum class CompMode { Distort, Refract, Raytrace };
/// "distort", "refract", "raytrace"; ValueError otherwise.
CompMode parse_comp_mode(const std::string& text);

/// The trace of one pixel.
struct DropSample {
  bool wet = false;         ///< the ray passed through water
  Vec2 sample_px{0, 0};     ///< pixel coordinate of the plate it sees
  float transmittance = 1;  ///< light through, relative to clean glass (0 on TIR)
  float reflectance = 0;    ///< Fresnel reflectance of the environment towards the camera
  float highlight = 0;      ///< specular highlight of the light (a multiple of its intensity)
  float thickness_m = 0;    ///< water crossed, for tint absorption
  Vec3 reflected{0, 0, 1};  ///< direction of the reflected ray towards the camera side (unit)
  WaterTexel water;         ///< the water where the ray crossed the pane (coverage 0: dry)
};

/// Distance (metres along the camera axis) of the scene behind pixel coordinate (px, py).
using SceneDepth = std::function<double(double px, double py)>;

struct OpticsSettings {
  double plate_distance_m = 10.0;
  SceneDepth depth;                  ///< per-pixel depth; plate_distance_m when empty
  Vec3 light_dir{-0.35, 0.6, 0.72};  ///< towards the light, camera side (normalised on use)
  double shininess = 400.0;
  double distort_strength = 1.0;  ///< distort mode: scale of the lens-like offset
  double distort_noise_px = 6.0;  ///< distort mode: fBm offset at 1 mm of water
  std::uint64_t noise_seed = 0;
};

class DropOptics {
 public:
  virtual ~DropOptics() = default;
  /// Traces pixel coordinate (px, py) (display-window relative; centres at +0.5).
  virtual DropSample trace(double px, double py) const = 0;
};

/// Shared state of the modes.
struct OpticsContext {
  const PaneGeometry& geometry;
  const WaterField& water;
  OpticsSettings settings;

  double scene_distance_m(double px, double py) const {
    return settings.depth ? settings.depth(px, py) : settings.plate_distance_m;
  }
};

/// The camera ray through a pixel: the camera, the unit direction, and where it meets the
/// glass's near face (z = 0).
struct CameraRay {
  Vec3 camera, direction, on_near_face;
};
CameraRay camera_ray(const PaneGeometry& g, double px, double py);

/// Pixel coordinate where a ray from `p` along `d` meets the scene plane z = z_scene.
Vec2 scene_hit_px(const PaneGeometry& g, const Vec3& p, const Vec3& d, double z_scene);

/// Phong-like specular highlight of the light along `light` (unit) seen along the mirror
/// direction `reflected`, weighted by the Fresnel reflectance.
float specular_highlight(const Vec3& reflected, const Vec3& light, double shininess,
                         double fresnel);

/// A ray reflected inside water on the far side of the glass, as it leaves the pane towards the
/// camera: through the parallel faces, water to air (the glass between does not change the
/// final direction); itself when the faces reflect it totally.
Vec3 leave_towards_camera(const Vec3& reflected_in_water);

/// The analytic modes (distort, refract). Raytrace is a RaytraceOptics (raytrace_optics.h) built
/// on the DropletMesh of the sim's VDB level set.
std::unique_ptr<DropOptics> make_drop_optics(CompMode mode, const OpticsContext& context);

}  // namespace rivulet::comp
