// fBm of lattice gradient noise (Perlin's improved fade), thesis 17.3-17.4. See fbm_noise.h.
#include "rivulet/comp/image/fbm_noise.h"

#include <cmath>

#include "rivulet/core/rng.h"

namespace rivulet::comp {

namespace {

inline double fade(double t) {
  return t * t * t * (t * (t * 6 - 15) + 10);
}

// 256 unit gradients at even angles; a lattice point picks one with the counter-based RNG.
struct GradientTable {
  double x[256], y[256];
  GradientTable() {
    for (int i = 0; i < 256; ++i) {
      x[i] = std::cos(i * 2 * M_PI / 256);
      y[i] = std::sin(i * 2 * M_PI / 256);
    }
  }
};

// The gradients of lattice point (i, j) for both channels, from one draw.
inline void gradients(std::int64_t i, std::int64_t j, std::uint64_t seed, double g[4]) {
  static const GradientTable table;
  core::RngKey key;
  key.seed = seed;
  key.frame = i;
  key.id = static_cast<std::uint64_t>(j);
  key.purpose = core::RngPurpose::Noise;
  const std::uint64_t r = core::random_u64(key);
  const std::size_t a = static_cast<std::size_t>(r >> 56),
                    b = static_cast<std::size_t>((r >> 48) & 255);
  g[0] = table.x[a];
  g[1] = table.y[a];
  g[2] = table.x[b];
  g[3] = table.y[b];
}

// Both channels of gradient noise at (x, y).
Imath::V2d noise2(double x, double y, std::uint64_t seed) {
  const double fx = std::floor(x), fy = std::floor(y);
  const auto i = static_cast<std::int64_t>(fx), j = static_cast<std::int64_t>(fy);
  const double u = x - fx, v = y - fy;
  double c0[4], c1[4];
  for (int k = 0; k < 4; ++k) {
    const int di = k & 1, dj = k >> 1;
    double g[4];
    gradients(i + di, j + dj, seed, g);
    c0[k] = g[0] * (u - di) + g[1] * (v - dj);
    c1[k] = g[2] * (u - di) + g[3] * (v - dj);
  }
  const double a = fade(u), b = fade(v);
  auto mix = [&](const double* c) {
    const double top = c[0] + (c[1] - c[0]) * a;
    const double bottom = c[2] + (c[3] - c[2]) * a;
    return (top + (bottom - top) * b) * 1.41421356;
  };
  return {mix(c0), mix(c1)};
}

}  // namespace

Imath::V2f fbm2(double x, double y, std::uint64_t seed, int octaves, double gain) {
  double sx = 0, sy = 0, amp = 1, norm = 0, freq = 1;
  for (int o = 0; o < octaves; ++o) {
    const Imath::V2d n = noise2(x * freq, y * freq, seed + static_cast<std::uint64_t>(o));
    sx += amp * n.x;
    sy += amp * n.y;
    norm += amp;
    amp *= gain;
    freq *= 2.0;
  }
  return {static_cast<float>(sx / norm), static_cast<float>(sy / norm)};
}

}  // namespace rivulet::comp
