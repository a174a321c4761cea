// The corner pin's homography: the rectangle's corners land on the quadrilateral's, the
// rectangle's centre on the crossing of the quadrilateral's diagonals (a projective map keeps
// lines and incidence), an identity pin is the identity, and a bow-tie is refused.
#include "rivulet/comp/image/homography.h"

#include <gtest/gtest.h>

#include "rivulet/core/error.h"

namespace rivulet::comp {
namespace {

// Where the lines a-c and b-d cross.
Vec2 crossing(const Vec2& a, const Vec2& c, const Vec2& b, const Vec2& d) {
  const Vec2 r = c - a, s = d - b;
  const double t = ((b.x - a.x) * s.y - (b.y - a.y) * s.x) / (r.x * s.y - r.y * s.x);
  return a + r * t;
}

TEST(Homography, FullFramePinIsTheIdentity) {
  const Homography h =
      Homography::rect_to_quad(320, 160, {Vec2(0, 160), Vec2(320, 160), Vec2(320, 0), Vec2(0, 0)});
  for (const Vec2& p : {Vec2(0.5, 0.5), Vec2(100.25, 37.5), Vec2(319.5, 159.5)}) {
    EXPECT_NEAR(h.apply(p).x, p.x, 1e-9);
    EXPECT_NEAR(h.apply(p).y, p.y, 1e-9);
  }
}

TEST(Homography, CornersAndCentreOfAPerspectiveQuad) {
  const std::array<Vec2, 4> q = {Vec2(120, 900), Vec2(1700, 1000), Vec2(1500, 200), Vec2(300, 100)};
  const Homography h = Homography::rect_to_quad(2000, 1000, q);
  const Vec2 rect[4] = {Vec2(0, 1000), Vec2(2000, 1000), Vec2(2000, 0), Vec2(0, 0)};
  for (int k = 0; k < 4; ++k) {
    EXPECT_NEAR(h.apply(rect[k]).x, q[k].x, 1e-6) << k;
    EXPECT_NEAR(h.apply(rect[k]).y, q[k].y, 1e-6) << k;
  }
  const Vec2 centre = crossing(q[0], q[2], q[1], q[3]);
  EXPECT_NEAR(h.apply(Vec2(1000, 500)).x, centre.x, 1e-6);
  EXPECT_NEAR(h.apply(Vec2(1000, 500)).y, centre.y, 1e-6);
  // The midpoint of the rectangle's left edge lies on the quad's left edge (lines stay lines).
  const Vec2 m = h.apply(Vec2(0, 500));
  const double cross = (q[3].x - q[0].x) * (m.y - q[0].y) - (q[3].y - q[0].y) * (m.x - q[0].x);
  EXPECT_NEAR(cross, 0.0, 1e-6);
  const Homography back = h.inverse();
  const Vec2 p(733.25, 412.5);
  EXPECT_NEAR(back.apply(h.apply(p)).x, p.x, 1e-6);
  EXPECT_NEAR(back.apply(h.apply(p)).y, p.y, 1e-6);
}

TEST(Homography, AffinePinScalesAndShifts) {
  // The pane on the left third, bottom third of a 300 x 150 frame (y down: rows 100-150).
  const Homography h = Homography::rect_to_quad(
      300, 150, {Vec2(0, 150), Vec2(100, 150), Vec2(100, 100), Vec2(0, 100)});
  EXPECT_NEAR(h.apply(Vec2(30, 60)).x, 10.0, 1e-9);
  EXPECT_NEAR(h.apply(Vec2(30, 60)).y, 120.0, 1e-9);
}

TEST(Homography, NonConvexAndDegeneratePinsAreRefused) {
  EXPECT_THROW(
      Homography::rect_to_quad(100, 100, {Vec2(0, 100), Vec2(100, 0), Vec2(100, 100), Vec2(0, 0)}),
      ValueError);  // bow-tie
  EXPECT_THROW(
      Homography::rect_to_quad(100, 100, {Vec2(0, 100), Vec2(50, 100), Vec2(100, 100), Vec2(0, 0)}),
      ValueError);  // three corners in a line
}

}  // namespace
}  // namespace rivulet::comp
