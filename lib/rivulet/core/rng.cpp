// Counter-based RNG: SplitMix64 finaliser chained over the key words (see rng.h).
#include "rivulet/core/rng.h"

#include <cmath>

namespace rivulet::core {

namespace {
constexpr std::uint64_t mix(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}
constexpr std::uint64_t absorb(std::uint64_t state, std::uint64_t word) {
  return mix(state + 0x9e3779b97f4a7c15ULL + word);
}
}  // namespace

std::uint64_t random_u64(const RngKey& key, std::uint64_t index) {
  std::uint64_t h = mix(key.seed ^ 0x5851f42d4c957f2dULL);
  h = absorb(h, static_cast<std::uint64_t>(key.frame));
  h = absorb(h, key.substep);
  h = absorb(h, key.id);
  h = absorb(h, static_cast<std::uint64_t>(key.purpose));
  return absorb(h, index);
}

double Rng::normal() {
  const double u1 = 1.0 - uniform();  // (0, 1]
  const double u2 = uniform();
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(6.283185307179586 * u2);
}

}  // namespace rivulet::core
