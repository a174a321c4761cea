// The thesis's distortion shader (17.3-17.4) on the water field. See distort_optics.h.
#include "rivulet/comp/optics/distort_optics.h"

#include <cmath>

#include "rivulet/comp/image/fbm_noise.h"
#include "rivulet/comp/optics/optics.h"

namespace rivulet::comp {

namespace {
constexpr double kNoiseCellM = 0.004;  // fBm cell on the glass
constexpr double kNoiseRefThicknessM = 1e-3;
}  // namespace

DistortOptics::DistortOptics(const OpticsContext& context) : context_(context) {
  const PaneGeometry& g = context.geometry;
  // A deviation of one radian moves the image by about D / (metres per pixel) pixels.
  const Vec2 a = g.pixel_to_pane(0, 0), b = g.pixel_to_pane(1, 0);
  px_per_radian_ = g.pane_distance_m() / std::abs(b.x - a.x);
}

DropSample DistortOptics::trace(double px, double py) const {
  DropSample out;
  out.sample_px = Vec2(px, py);
  const Vec2 p = context_.geometry.pixel_to_pane(px, py);
  const WaterTexel w = context_.water.sample(p.x, p.y);
  out.water = w;
  if (!(w.coverage > 0)) return out;
  out.wet = true;
  out.thickness_m = w.thickness_m;
  const double nz = std::max(1e-3, std::abs(static_cast<double>(w.nz)));
  const double hx = -w.nx / nz, hy = -w.ny / nz;  // grad h, pane axes (y up)
  const double k = (kIorWater - 1.0) * context_.settings.distort_strength * px_per_radian_;
  const Imath::V2f f = fbm2(p.x / kNoiseCellM, p.y / kNoiseCellM, context_.settings.noise_seed);
  const double noise_px = context_.settings.distort_noise_px * w.thickness_m / kNoiseRefThicknessM;
  // A cap bends rays towards its axis (right of its top, where hx < 0, towards -x); far behind the
  // focus the ray lands on the other side: the image is inverted. Image y runs down.
  out.sample_px += Vec2(hx * k + f.x * noise_px, -hy * k + f.y * noise_px);
  const Vec3 n(w.nx, w.ny, w.nz);
  const Vec3 view(0, 0, context_.geometry.glass().side == sim::DropsSide::Far ? -1.0 : 1.0);
  const double r = fresnel_reflectance(view, n, kIorWater, kIorAir);
  out.reflectance = static_cast<float>(r);
  out.reflected = reflect(context_.geometry.ray_direction(px, py), n.normalized());
  out.transmittance = static_cast<float>(1.0 - r);
  return out;
}

}  // namespace rivulet::comp
