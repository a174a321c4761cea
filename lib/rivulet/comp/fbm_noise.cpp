// fBm of lattice gradient noise (Perlin's improved fade), thesis 17.3-17.4. See fbm_noise.h.
#include "rivulet/comp/fbm_noise.h"

#include <cmath>

#include "rivulet/core/rng.h"

namespace rivulet::comp {

namespace {

inline double fade(double t) {
  return t * t * t * (t * (t * 6 - 15) + 10);
}

// Gradient of lattice point (i, j) for channel c: a unit vector at a random angle.
inline void gradient(std::int64_t i, std::int64_t j, std::uint64_t seed, int c, double& gx,
                     double& gy) {
  core::RngKey key;
  key.seed = seed;
  key.frame = i;
  key.substep = static_cast<std::uint32_t>(c);
  key.id = static_cast<std::uint64_t>(j);
  key.purpose = core::RngPurpose::Noise;
  const double angle = static_cast<double>(core::random_u64(key) >> 11) * 0x1.0p-53 * 2 * M_PI;
  gx = std::cos(angle);
  gy = std::sin(angle);
}

double noise(double x, double y, std::uint64_t seed, int c) {
  const double fx = std::floor(x), fy = std::floor(y);
  const auto i = static_cast<std::int64_t>(fx), j = static_cast<std::int64_t>(fy);
  const double u = x - fx, v = y - fy;
  double corner[4];
  for (int k = 0; k < 4; ++k) {
    const int di = k & 1, dj = k >> 1;
    double gx, gy;
    gradient(i + di, j + dj, seed, c, gx, gy);
    corner[k] = gx * (u - di) + gy * (v - dj);
  }
  const double a = fade(u), b = fade(v);
  const double top = corner[0] + (corner[1] - corner[0]) * a;
  const double bottom = corner[2] + (corner[3] - corner[2]) * a;
  return (top + (bottom - top) * b) * 1.41421356;
}

}  // namespace

Imath::V2f fbm2(double x, double y, std::uint64_t seed, int octaves, double gain) {
  double sx = 0, sy = 0, amp = 1, norm = 0, freq = 1;
  for (int o = 0; o < octaves; ++o) {
    sx += amp * noise(x * freq, y * freq, seed + static_cast<std::uint64_t>(o), 0);
    sy += amp * noise(x * freq, y * freq, seed + static_cast<std::uint64_t>(o), 1);
    norm += amp;
    amp *= gain;
    freq *= 2.0;
  }
  return {static_cast<float>(sx / norm), static_cast<float>(sy / norm)};
}

}  // namespace rivulet::comp
