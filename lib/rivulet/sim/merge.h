/// @file merge.h
/// @brief Merging of touching drops, the thesis's Algorithm 1 without its O(N^2) loop: a
/// uniform grid hash (cells at least one largest contact diameter wide, so touching discs are
/// in neighbouring cells) finds pairs whose contact discs overlap; each connected group becomes
/// one drop at the mass-weighted centre with the summed momentum, keeping the id (and slot) of
/// its largest member. Deterministic: pairs are found and groups summed in index order.
#pragma once

#include <cstdint>
#include <vector>

#include "rivulet/sim/droplet.h"

namespace rivulet::sim {

/// Merges `from` into `into` (Algorithm 1): volumes add, centre and velocity are the
/// volume-weighted means (momentum conserved), the larger one's id stays.
void merge_pair(Droplet& into, const Droplet& from);

/// Reusable buffers for merging (no allocation per substep once warm).
class MergeGrid {
 public:
  /// Merges every group of drops whose discs (radius_m[i]) overlap, where at least one drop of
  /// each touching pair has active[i] set. Drops merged away get alive[i] = 0; survivors that
  /// grew get active[i] = 1 (so a caller may repeat until nothing merges). Returns the number
  /// of drops merged away.
  std::size_t merge(std::vector<Droplet>& drops, std::vector<double>& radius_m,
                    std::vector<std::uint8_t>& active, std::vector<std::uint8_t>& alive,
                    double pane_w_m, double pane_h_m);

 private:
  std::uint32_t find(std::uint32_t i);

  std::vector<std::uint32_t> cell_start_, order_, cell_of_, parent_;
  std::vector<std::uint32_t> pairs_;
};

}  // namespace rivulet::sim
