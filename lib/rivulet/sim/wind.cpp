// Wind: thesis 13.4 (target point), aerodynamic drag on a spherical cap.
#include "rivulet/sim/wind.h"

#include <cmath>
#include <string>

#include "rivulet/core/error.h"

#include "rivulet/sim/constants.h"

namespace rivulet::sim {

double cap_frontal_area_m2(double a, double theta) {
  const double s = std::sin(theta);
  if (s <= 1e-9) return 0.0;
  const double r = a / s;
  return r * r * (theta - s * std::cos(theta));
}

Vec2 wind_velocity_m_s(const WindParams& wind, const Map2D& flow, double w, double h, double x,
                       double y, double frame) {
  const auto v = wind.vector_m_s.at(frame);
  Vec2 u{v[0], v[1]};
  if (wind.has_target) {
    const double dx = wind.target_x_m - x, dy = wind.target_y_m - y;
    const double d = std::sqrt(dx * dx + dy * dy);
    if (d > 1e-12) {
      u.x += wind.target_speed_m_s * dx / d;
      u.y += wind.target_speed_m_s * dy / d;
    }
  }
  if (!flow.empty() && flow.channels >= 2) {
    const double fu = x / w, fv = y / h;
    u.x += (2.0 * flow.sample(fu, fv, 0) - 1.0) * wind.flow_scale_m_s;
    u.y += (2.0 * flow.sample(fu, fv, 1) - 1.0) * wind.flow_scale_m_s;
  }
  return u;
}

void check_flow_map(const Map2D& flow) {
  if (flow.empty() || flow.channels >= 2) return;
  throw ValueError("has " + std::to_string(flow.channels) +
                   " channel; a flow map needs 2 (air velocity x, y)");
}

double drag_damping_kg_s(double area, double cd, Vec2 rel) {
  return 0.5 * kAirDensity_kg_m3 * cd * area * std::sqrt(rel.x * rel.x + rel.y * rel.y);
}

}  // namespace rivulet::sim
