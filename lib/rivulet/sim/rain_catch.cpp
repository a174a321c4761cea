// Rain from a direction: the catch R (u_rel . n_hat) / v_t(D) per size class (Gunn & Kinzer
// 1949 fall speeds, Marshall & Palmer 1948 sizes).
#include "rivulet/sim/rain_catch.h"

#include <algorithm>
#include <cmath>

#include "rivulet/sim/constants.h"
#include "rivulet/sim/rain.h"

namespace rivulet::sim {

Vec3 down_direction(double tilt_rad, DropsSide side) {
  const double z = std::cos(tilt_rad);
  return {0.0, -std::sin(tilt_rad), side == DropsSide::Far ? z : -z};
}

Vec3 wet_face_normal(DropsSide side) {
  return {0.0, 0.0, side == DropsSide::Far ? -1.0 : 1.0};
}

RainGeometry rain_geometry(const PaneParams& pane, const WindParams& wind) {
  RainGeometry g;
  g.down = down_direction(pane.tilt_deg * kPi / 180.0, pane.drops_side);
  g.normal = wet_face_normal(pane.drops_side);
  g.air_rel_m_s = {wind.air_m_s[0] - pane.velocity_m_s[0], wind.air_m_s[1] - pane.velocity_m_s[1],
                   wind.air_m_s[2] - pane.velocity_m_s[2]};
  return g;
}

Vec3 rain_relative_velocity(const RainGeometry& g, double v_t) {
  return {v_t * g.down.x + g.air_rel_m_s.x, v_t * g.down.y + g.air_rel_m_s.y,
          v_t * g.down.z + g.air_rel_m_s.z};
}

double catch_factor(const RainGeometry& g, double v_t) {
  if (v_t <= 0) return 0.0;
  return std::max(0.0, -dot(rain_relative_velocity(g, v_t), g.normal)) / v_t;
}

double max_catch_factor(const RainGeometry& g, double d_min_m, double d_max_m) {
  return std::max(catch_factor(g, terminal_speed_m_s(d_min_m * 1e3)),
                  catch_factor(g, terminal_speed_m_s(d_max_m * 1e3)));
}

double mean_catch_factor(const RainGeometry& g, double rate_mm_h, double d_min_m, double d_max_m) {
  // Volume flux per size: D^3 N(D) v_t(D), N(D) ~ e^(-Lambda D); midpoint rule in D.
  const double lambda = marshall_palmer_lambda_per_mm(rate_mm_h);
  const int n = 2000;
  const double lo = d_min_m * 1e3, step = (d_max_m - d_min_m) * 1e3 / n;
  double flux = 0, caught = 0;
  for (int k = 0; k < n; ++k) {
    const double d = lo + (k + 0.5) * step;
    const double v = terminal_speed_m_s(d);
    const double w = d * d * d * std::exp(-lambda * d) * v;
    flux += w;
    caught += w * catch_factor(g, v);
  }
  return flux > 0 ? caught / flux : 0.0;
}

}  // namespace rivulet::sim
