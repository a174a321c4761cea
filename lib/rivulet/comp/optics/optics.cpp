// Snell's law and Fresnel reflectance (thesis 2.11, 17.6). See optics.h.
#include "rivulet/comp/optics/optics.h"

#include <algorithm>
#include <cmath>

namespace rivulet::comp {

std::optional<Vec3> refract(const Vec3& d, const Vec3& n, double n1, double n2) {
  Vec3 nf = n;
  double cos_i = -d.dot(nf);
  if (cos_i < 0) {
    nf = -nf;
    cos_i = -cos_i;
  }
  const double eta = n1 / n2;
  const double k = 1.0 - eta * eta * (1.0 - cos_i * cos_i);
  if (k < 0) return std::nullopt;
  return d * eta + nf * (eta * cos_i - std::sqrt(k));  // unit when d and n are
}

Vec3 reflect(const Vec3& d, const Vec3& n) {
  return d - n * (2.0 * d.dot(n));
}

double fresnel_reflectance(const Vec3& d, const Vec3& n, double n1, double n2) {
  const double cos_i = std::min(1.0, std::abs(d.dot(n)));
  const double sin_t = n1 / n2 * std::sqrt(std::max(0.0, 1.0 - cos_i * cos_i));
  if (sin_t >= 1.0) return 1.0;
  const double cos_t = std::sqrt(1.0 - sin_t * sin_t);
  const double rs = (n1 * cos_i - n2 * cos_t) / (n1 * cos_i + n2 * cos_t);
  const double rp = (n1 * cos_t - n2 * cos_i) / (n1 * cos_t + n2 * cos_i);
  return 0.5 * (rs * rs + rp * rp);
}

}  // namespace rivulet::comp
