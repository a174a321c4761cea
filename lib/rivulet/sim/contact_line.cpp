// The contact-line shape law and footprint (contact_line.h; Podgorski, Flesselles & Limat 2001;
// Le Grand, Daerr & Limat 2005; Cox-Voinov dynamic angles).
#include "rivulet/sim/contact_line.h"

#include <algorithm>
#include <cmath>

#include "rivulet/sim/constants.h"
#include "rivulet/sim/pearling.h"

namespace rivulet::sim {

namespace {
/// Corners sharper than this half-angle are drawn at it (the cusp, which pearls off).
constexpr double kMinCornerHalfAngleRad = 25.0 * kPi / 180.0;
constexpr int kAreaSamples = 96;

std::uint64_t mix(std::uint64_t z) {  // SplitMix64 finaliser
  z += 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}
double unit(std::uint64_t z) {
  return static_cast<double>(z >> 11) * 0x1.0p-53;
}

/// A semi-axis (over the round base radius) whose end meets the glass at `angle`, for a cap whose
/// mean angle has tan(theta/2) = t_mean: sqrt(t_mean / tan(angle / 2)). The square root because
/// a drop's angle changes along its whole profile, not only at its edge (the edge alone would
/// stretch a 45/15 degree drop twofold the moment it starts to slide).
double semi_axis(double t_mean, double angle_rad) {
  return std::sqrt(t_mean / std::tan(0.5 * std::min(angle_rad, 0.999 * kPi)));
}

/// Rear tip distance of a corner tangent to the rear ellipse (rear, half_width) at cot phi.
double tip_distance(double rear, double half_width, double corner_cot) {
  return std::sqrt(rear * rear + half_width * half_width * corner_cot * corner_cot);
}

/// Footprint area over pi, without the pinned outline's modes.
double area_over_pi(double front, double rear, double half_width, double corner_cot) {
  double area = 0.5 * half_width * (front + rear);
  if (corner_cot > 0) {
    const double d = tip_distance(rear, half_width, corner_cot) / rear;
    area += rear * half_width * (std::sqrt(d * d - 1) - std::acos(1 / d)) / kPi;
  }
  return area;
}
}  // namespace

ShapeAngles shape_angles(double advancing_rad, double receding_rad, double mean_rad) {
  ShapeAngles a;
  a.advancing_rad = advancing_rad;
  a.receding_rad = receding_rad;
  a.mean_rad = mean_rad;
  a.tan_half_mean = std::tan(0.5 * mean_rad);
  a.advancing3 = advancing_rad * advancing_rad * advancing_rad;
  a.receding3 = receding_rad * receding_rad * receding_rad;
  a.corner_ca = corner_capillary_number(receding_rad);
  a.band_lo = semi_axis(a.tan_half_mean, advancing_rad);
  a.band_hi = semi_axis(a.tan_half_mean, std::max(receding_rad, 1e-3));
  return a;
}

ContactLine running_shape(double capillary_number, double ux, double uy, const ShapeAngles& a) {
  ContactLine s;
  s.axis_x = ux;
  s.axis_y = uy;
  const double ca = std::max(0.0, capillary_number);
  const double theta_f = std::cbrt(a.advancing3 + 90 * ca);
  const double floor3 = a.receding3 / 8;  // the rear keeps theta_r / 2 at least
  const double theta_b = std::cbrt(std::max(a.receding3 - 90 * ca, floor3));
  s.front = semi_axis(a.tan_half_mean, theta_f);
  s.rear = semi_axis(a.tan_half_mean, theta_b);
  s.half_width = 1;
  const double ca_c = a.corner_ca;
  if (ca > ca_c) {
    const double phi = std::max(corner_half_angle_rad(ca, ca_c), kMinCornerHalfAngleRad);
    s.corner_cot = std::cos(phi) / std::sin(phi);
  }
  return s;
}

ContactLine resting_shape(const ContactLine& now, const ShapeAngles& a, double pinning,
                          double noise) {
  ContactLine t = now;
  const double lo = a.band_lo, hi = a.band_hi;
  const double p = std::clamp(pinning, 0.0, 1.0);
  const double band_lo = 1 - (1 - std::min(lo, 1.0)) * p, band_hi = 1 + (std::max(hi, 1.0) - 1) * p;
  // each end's angle follows from its semi-axis at the normalised scale
  const double scale = 1 / std::sqrt(area_over_pi(now.front, now.rear, now.half_width, 0));
  t.front = std::clamp(now.front * scale, band_lo, band_hi);
  t.rear = std::clamp(now.rear * scale, band_lo, band_hi);
  t.half_width = std::clamp(now.half_width * scale, band_lo, band_hi);
  t.corner_cot = 0;
  t.noise = noise;
  return t;
}

void relax_toward(ContactLine& shape, const ContactLine& target, double rate) {
  shape.axis_x = target.axis_x;
  shape.axis_y = target.axis_y;
  shape.front += (target.front - shape.front) * rate;
  shape.rear += (target.rear - shape.rear) * rate;
  shape.half_width += (target.half_width - shape.half_width) * rate;
  shape.corner_cot += (target.corner_cot - shape.corner_cot) * rate;
  shape.noise += (target.noise - shape.noise) * rate;
}

double shape_relax_time_s(double base_radius_m, double mean_angle_rad, double friction_beta) {
  return friction_beta * kWaterViscosity_Pa_s * base_radius_m /
         (kWaterSurfaceTension_N_m * mean_angle_rad * mean_angle_rad);
}

ContactLine merged_shape(double dx, double dy, double a1, double a2, double a) {
  ContactLine s;
  const double d = std::sqrt(dx * dx + dy * dy);
  if (!(d > 0) || !(a > 0)) return s;
  s.axis_x = dx / d;
  s.axis_y = dy / d;
  s.front = s.rear = 0.5 * (d + a1 + a2) / a;
  s.half_width = std::max(a1, a2) / a;
  return s;
}

double footprint_half_width(const ContactLine& shape) {
  if (shape.front == 1 && shape.rear == 1 && shape.half_width == 1 && shape.corner_cot == 0)
    return 1;
  return shape.half_width /
         std::sqrt(area_over_pi(shape.front, shape.rear, shape.half_width, shape.corner_cot));
}

Footprint::Footprint(const ContactLine& shape, std::uint64_t drop_id) {
  round_ = shape.round();
  if (round_) return;
  const double n = std::hypot(shape.axis_x, shape.axis_y);
  ax_ = n > 0 ? shape.axis_x / n : 0.0;
  ay_ = n > 0 ? shape.axis_y / n : -1.0;
  front_ = std::max(shape.front, 1e-3);
  rear_ = std::max(shape.rear, 1e-3);
  half_width_ = std::max(shape.half_width, 1e-3);
  corner_cot_ = std::max(shape.corner_cot, 0.0);
  tip_ = rear_;
  if (corner_cot_ > 0) {
    tip_ = tip_distance(rear_, half_width_, corner_cot_);
    const double d = tip_ / rear_;
    span_ = half_width_ / rear_ * std::sqrt(d * d - 1);
  }
  double noise_sum = 0;
  if (shape.noise != 0) {
    std::uint64_t h = mix(drop_id ^ 0x5eed0f0071e5ULL);
    for (int k = 0; k < 4; ++k) {
      h = mix(h);
      const double amp = shape.noise * (0.5 + 0.5 * unit(h)) / (k + 1);
      h = mix(h);
      const double phase = 2 * kPi * unit(h);
      noise_re_[k] = amp * std::cos(phase);
      noise_im_[k] = amp * std::sin(phase);
      noise_sum += std::abs(amp);
    }
  }
  double area;
  if (shape.noise == 0) {
    area = area_over_pi(front_, rear_, half_width_, corner_cot_);
  } else {  // the modes: trapezoid rule over the (periodic) contact radius
    double sum = 0;
    for (int k = 0; k < kAreaSamples; ++k) {
      const double psi = 2 * kPi * (k + 0.5) / kAreaSamples;
      const double r = unscaled(std::cos(psi), std::sin(psi));
      sum += r * r;
    }
    area = 0.5 * sum * (2 * kPi / kAreaSamples) / kPi;
  }
  scale_ = 1 / std::sqrt(area);
  max_radius_ = scale_ * std::max({front_, tip_, half_width_}) * (1 + noise_sum);
}

double Footprint::unscaled(double cl, double sl) const {
  const double across = std::abs(sl);
  double r;
  if (cl >= 0) {
    const double p = cl / front_, q = sl / half_width_;
    r = 1 / std::sqrt(p * p + q * q);
  } else {
    const double p = cl / rear_, q = sl / half_width_;
    r = 1 / std::sqrt(p * p + q * q);
    if (corner_cot_ > 0 && across <= -cl * span_) {
      r = std::max(r, tip_ / (across * corner_cot_ - cl));
    }
  }
  if (noise_re_[0] != 0 || noise_im_[0] != 0) {
    double zr = cl, zi = sl;  // (cl + i sl)^k for k = 2..5
    double modulation = 1;
    for (int k = 0; k < 4; ++k) {
      const double nr = zr * cl - zi * sl, ni = zr * sl + zi * cl;
      zr = nr;
      zi = ni;
      modulation += noise_re_[k] * zr - noise_im_[k] * zi;
    }
    r *= modulation;
  }
  return r;
}

double Footprint::radius(double c, double s) const {
  if (round_) return 1;
  return scale_ * unscaled(c * ax_ + s * ay_, s * ax_ - c * ay_);
}

}  // namespace rivulet::sim
