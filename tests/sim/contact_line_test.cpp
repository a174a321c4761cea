// Tests of the contact-line shape (contact_line.h) against what Podgorski, Flesselles & Limat
// 2001 and Le Grand, Daerr & Limat 2005 report of running drops, and of the footprint's area,
// worked out here by quadrature of the contact radius, independently of the code's own sums.
#include "rivulet/sim/contact_line.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "rivulet/sim/pearling.h"

namespace rivulet::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180;

// The 45/15 degree window glass of the presets.
const ShapeAngles kGlass = shape_angles(45 * kDeg, 15 * kDeg, 30 * kDeg);

double area_over_pi(const Footprint& f) {  // (1/2) integral of r^2 dpsi, 20 000 samples
  const int n = 20000;
  double s = 0;
  for (int k = 0; k < n; ++k) {
    const double psi = 2 * kPi * (k + 0.5) / n;
    const double r = f.radius(std::cos(psi), std::sin(psi));
    s += r * r;
  }
  return 0.5 * s * (2 * kPi / n) / kPi;
}

// The contact line as points (x along the motion, y across) at n angles.
std::vector<std::pair<double, double>> outline(const Footprint& f, double ux, double uy, int n) {
  std::vector<std::pair<double, double>> pts;
  for (int k = 0; k < n; ++k) {
    const double psi = 2 * kPi * k / n;
    const double c = std::cos(psi), s = std::sin(psi);
    const double r = f.radius(c, s);
    pts.push_back({r * (c * ux + s * uy), r * (s * ux - c * uy)});
  }
  return pts;
}

// Half-angle of the rear tip, from the contact line's points on one side at `near` and `far` of
// the footprint's length ahead of the tip (a chord of the side, measured on the outline).
double rear_half_angle_rad(const Footprint& f, double near = 0.005, double far = 0.02) {
  const auto pts = outline(f, 0, -1, 200000);
  double tip = 0;
  for (const auto& p : pts) tip = std::min(tip, p.first);
  const double length = f.length();
  auto half_width_at = [&](double x) {  // widest |y| among points within a thin slice at x
    double w = 0;
    for (const auto& p : pts)
      if (std::abs(p.first - x) < 2e-4 * length) w = std::max(w, std::abs(p.second));
    return w;
  };
  const double x1 = tip + near * length, x2 = tip + far * length;
  return std::atan2(half_width_at(x2) - half_width_at(x1), x2 - x1);
}

double theta_r() {
  return kGlass.receding_rad;
}
double ca_c() {
  return corner_capillary_number(theta_r());
}

TEST(ContactLine, AResetDropIsRound) {
  const Footprint f(ContactLine{}, 7);
  EXPECT_TRUE(f.round());
  EXPECT_EQ(f.radius(0.6, 0.8), 1.0);
}

// Volume is conserved by any shape: each footprint's area is that of the round cap.
TEST(ContactLine, EveryShapeKeepsTheRoundCapsArea) {
  std::vector<ContactLine> shapes;
  for (double f : {0.1, 0.5, 0.9, 1.1, 1.5, 1.95})
    shapes.push_back(running_shape(f * ca_c(), 0.6, -0.8, kGlass));
  shapes.push_back(merged_shape(0.004, 0.001, 0.002, 0.0015, std::cbrt(8e-9 + 3.375e-9)));
  ContactLine pinned = resting_shape(ContactLine{}, kGlass, 0.5, 0.1);
  shapes.push_back(pinned);
  ContactLine stopped = shapes[3];
  stopped.noise = 0.2;
  shapes.push_back(stopped);
  for (std::size_t k = 0; k < shapes.size(); ++k) {
    const Footprint f(shapes[k], 1000 + k);
    EXPECT_NEAR(area_over_pi(f), 1.0, 2e-3) << "shape " << k;
  }
}

// Le Grand et al.: faster drops become longer and thinner (their height stays, which the
// footprint keeps by construction; height_field_test measures it on the water).
TEST(ContactLine, FasterDropsAreLongerAndThinner) {
  double last_aspect = 1, last_width = 2;
  for (double f : {0.2, 0.4, 0.6, 0.8, 1.0, 1.3, 1.6, 2.0}) {
    const Footprint fp(running_shape(f * ca_c(), 0, -1, kGlass), 1);
    const double aspect = fp.length() / fp.width();
    EXPECT_GT(aspect, last_aspect) << "Ca/Ca_c = " << f;
    EXPECT_LT(fp.width(), last_width) << "Ca/Ca_c = " << f;
    last_aspect = aspect;
    last_width = fp.width();
  }
  EXPECT_LT(last_aspect, 4);  // a drop, not a rivulet
  // the front is the steep end: shorter than the rear
  const ContactLine s = running_shape(0.5 * ca_c(), 0, -1, kGlass);
  EXPECT_LT(s.front, s.rear);
}

// Podgorski et al.: rounded below the onset, then a corner whose opening goes from flat (180
// degrees) to 60 degrees, where it turns into the pearling cusp (Ca_p = 2 Ca_c, pearling.h).
// Le Grand et al.: past the onset Ca sin(phi) stays at its critical value. Measured on the
// outline; tolerance 2 degrees (the chord's curvature).
TEST(ContactLine, TheRearCornerOpensAtTheOnsetAndClosesTo60DegreesAtPearling) {
  EXPECT_EQ(running_shape(0.99 * ca_c(), 0, -1, kGlass).corner_cot, 0.0);
  const double rounded =
      rear_half_angle_rad(Footprint(running_shape(0.99 * ca_c(), 0, -1, kGlass), 1));
  EXPECT_GT(rounded / kDeg, 60);  // a rounded rear: its chord near the tip is steep
  for (double f : {1.2, 1.5, 2.0}) {
    const double ca = f * ca_c();
    const double phi = rear_half_angle_rad(Footprint(running_shape(ca, 0, -1, kGlass), 1));
    EXPECT_NEAR(phi / kDeg, std::asin(1 / f) / kDeg, 2.0) << "Ca/Ca_c = " << f;
    EXPECT_NEAR(ca * std::sin(phi), ca_c(), 0.04 * ca_c()) << "Ca/Ca_c = " << f;
  }
  const double at_pearling = rear_half_angle_rad(
      Footprint(running_shape(pearling_capillary_number(theta_r()), 0, -1, kGlass), 1));
  EXPECT_NEAR(2 * at_pearling / kDeg, 60, 4);
}

// A resting drop relaxes toward round, but no further than the pinning band allows: with the
// whole band (pinning 1) an end whose angle is within [theta_r, theta_a] stays where it is.
TEST(ContactLine, RestingDropsRelaxIntoThePinningBand) {
  ContactLine stretched = merged_shape(0.004, 0, 0.002, 0.002, std::cbrt(2.0) * 0.002);
  const ContactLine free = resting_shape(stretched, kGlass, 0.0, 0.0);
  EXPECT_DOUBLE_EQ(free.front, 1.0);
  EXPECT_DOUBLE_EQ(free.half_width, 1.0);
  const ContactLine held = resting_shape(stretched, kGlass, 1.0, 0.0);
  const double scale = 1 / std::sqrt(stretched.front * stretched.half_width);
  // tan(15)/tan(7.5) band: the merged drop's ends (front = 1.59 at area scale) are inside it
  EXPECT_NEAR(held.front, stretched.front * scale, 1e-12);
  ContactLine s = stretched;
  for (int k = 0; k < 200; ++k) relax_toward(s, free, 0.05);
  EXPECT_NEAR(Footprint(s, 1).length() / Footprint(s, 1).width(), 1.0, 1e-3);
}

// The relaxation time of the contact line: beta eta a / (gamma theta^2), 10 ms for a 2 mm drop
// at 30 degrees with beta = 100.
TEST(ContactLine, RelaxationTimeIsTheLinesOwn) {
  EXPECT_NEAR(shape_relax_time_s(2e-3, 30 * kDeg, 100),
              100 * 1e-3 * 2e-3 / (0.072 * std::pow(30 * kDeg, 2)), 1e-12);
}

// The pinned outline: irregular (the radius varies by several percent round the drop), the same
// for the same drop, another for another.
TEST(ContactLine, PinnedOutlinesAreIrregularAndTheDropsOwn) {
  ContactLine s;
  s.noise = 0.1;
  const Footprint a(s, 11), b(s, 11), c(s, 12);
  double lo = 10, hi = 0, diff = 0;
  for (int k = 0; k < 360; ++k) {
    const double cs = std::cos(k * kDeg), sn = std::sin(k * kDeg);
    const double r = a.radius(cs, sn);
    lo = std::min(lo, r);
    hi = std::max(hi, r);
    EXPECT_EQ(r, b.radius(cs, sn));
    diff = std::max(diff, std::abs(r - c.radius(cs, sn)));
  }
  EXPECT_GT(hi - lo, 0.05);
  EXPECT_LT(hi - lo, 0.5);
  EXPECT_GT(diff, 0.01);
}

}  // namespace
}  // namespace rivulet::sim
