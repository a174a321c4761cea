// Square-to-quadrilateral homography in closed form (Heckbert 1989, 2.2.3). See homography.h.
#include "rivulet/comp/image/homography.h"

#include <cmath>

#include <Imath/ImathMatrix.h>

#include "rivulet/core/error.h"

namespace rivulet::comp {

Homography::Homography() : m_{1, 0, 0, 0, 1, 0, 0, 0, 1} {}

Homography Homography::rect_to_quad(double width, double height,
                                    const std::array<Vec2, 4>& corners) {
  // Convex and non-degenerate: the cross products at the four corners share one sign.
  int positive = 0, negative = 0;
  for (int k = 0; k < 4; ++k) {
    const Vec2& a = corners[k];
    const Vec2& b = corners[(k + 1) % 4];
    const Vec2& c = corners[(k + 2) % 4];
    const double cross = (b.x - a.x) * (c.y - b.y) - (b.y - a.y) * (c.x - b.x);
    if (cross > 1e-9) ++positive;
    if (cross < -1e-9) ++negative;
  }
  if (!(positive == 4 || negative == 4)) {
    throw ValueError(
        "the four corners do not make a convex quadrilateral (expected in the order "
        "bottom-left, bottom-right, top-right, top-left)");
  }
  // Unit square (u, v), v up: (0,0) bottom-left, (1,0) bottom-right, (1,1) top-right, (0,1)
  // top-left.
  const double x0 = corners[0].x, y0 = corners[0].y, x1 = corners[1].x, y1 = corners[1].y;
  const double x2 = corners[2].x, y2 = corners[2].y, x3 = corners[3].x, y3 = corners[3].y;
  const double dx1 = x1 - x2, dx2 = x3 - x2, dx3 = x0 - x1 + x2 - x3;
  const double dy1 = y1 - y2, dy2 = y3 - y2, dy3 = y0 - y1 + y2 - y3;
  const double det = dx1 * dy2 - dx2 * dy1;
  const double g = (dx3 * dy2 - dx2 * dy3) / det, h = (dx1 * dy3 - dx3 * dy1) / det;
  const double a = x1 - x0 + g * x1, b = x3 - x0 + h * x3, c = x0;
  const double d = y1 - y0 + g * y1, e = y3 - y0 + h * y3, f = y0;
  // Then the rectangle (y down) onto the unit square: u = x / width, v = 1 - y / height.
  const double su = 1.0 / width, sv = -1.0 / height;
  Homography out;
  out.m_ = {a * su, b * sv, b + c, d * su, e * sv, e + f, g * su, h * sv, h + 1};
  return out;
}

Vec2 Homography::apply(const Vec2& p) const {
  const double w = m_[6] * p.x + m_[7] * p.y + m_[8];
  return {(m_[0] * p.x + m_[1] * p.y + m_[2]) / w, (m_[3] * p.x + m_[4] * p.y + m_[5]) / w};
}

Homography Homography::inverse() const {
  const Imath::M33d m(m_[0], m_[1], m_[2], m_[3], m_[4], m_[5], m_[6], m_[7], m_[8]);
  const Imath::M33d inv = m.inverse();
  Homography out;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) out.m_[static_cast<std::size_t>(r * 3 + c)] = inv[r][c];
  }
  return out;
}

}  // namespace rivulet::comp
