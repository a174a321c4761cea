/// @file rng.h
/// @brief Counter-based random numbers: a draw is a pure function of (seed, frame, substep,
/// drop id, purpose, index), so results do not depend on thread scheduling or iteration order
/// (the idea of Salmon et al. 2011, "Parallel random numbers: as easy as 1, 2, 3"; the mixing is
/// SplitMix64's finaliser applied over the key words).
#pragma once

#include <cstdint>

namespace rivulet::core {

/// What a draw is for; distinct purposes give independent streams.
enum class RngPurpose : std::uint32_t {
  Emit = 1,
  DropSize = 2,
  Meander = 3,
  Split = 4,
  Bead = 5,
  Scatter = 6,
  Noise = 7,
  Plate = 8,
  User = 100,
};

/// The key of one stream of draws.
struct RngKey {
  std::uint64_t seed = 0;
  std::int64_t frame = 0;
  std::uint32_t substep = 0;
  std::uint64_t id = 0;
  RngPurpose purpose = RngPurpose::User;
};

/// The index-th 64-bit draw of the stream `key`.
std::uint64_t random_u64(const RngKey& key, std::uint64_t index = 0);

/// A stream of draws for one key: next() returns draw 0, 1, 2, ... of that key.
class Rng {
 public:
  explicit Rng(const RngKey& key) : key_(key) {}
  std::uint64_t next_u64() { return random_u64(key_, counter_++); }
  /// Uniform in [0, 1) with 53 random bits.
  double uniform() { return static_cast<double>(next_u64() >> 11) * 0x1.0p-53; }
  /// Uniform in [lo, hi).
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  /// Standard normal (Box-Muller, two draws).
  double normal();
  std::uint64_t counter() const { return counter_; }

 private:
  RngKey key_;
  std::uint64_t counter_ = 0;
};

}  // namespace rivulet::core
