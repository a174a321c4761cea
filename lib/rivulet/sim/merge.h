/// @file merge.h
/// @brief Merging of touching drops, the thesis's Algorithm 1 without its O(N^2) loop: a
/// uniform grid hash (cells at least one largest contact diameter wide, so touching discs are
/// in neighbouring cells) finds pairs whose contact discs overlap; each connected group becomes
/// one drop at the mass-weighted centre with the summed momentum, keeping the id (and slot) of
/// its largest member. Deterministic: pairs are found and groups summed in index order.
/// Linear in memory and time however the drops lie: touching pairs join union-find groups as they
/// are found (none is stored), and drops at one point (a cell holding many) are first folded into
/// one grid entry, so 200k coincident drops cost what 200k scattered ones do.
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

  /// Bytes held by the buffers (for the tests and the benchmark of memory per drop).
  std::size_t scratch_bytes() const;

 private:
  std::uint32_t find(std::uint32_t i);
  /// Joins the groups of a and b; the root stays the member of largest volume (ties: lowest index).
  void unite(const std::vector<Droplet>& drops, std::uint32_t a, std::uint32_t b);
  /// Folds the drops of each crowded cell that share one exact position into one grid entry.
  void fold_coincident(const std::vector<Droplet>& drops, std::size_t n_cells);
  /// Finds touching pairs among the grid entries and unites them; false when none touch.
  bool unite_touching(const std::vector<Droplet>& drops, int cols, int rows);

  std::vector<std::uint32_t> cell_start_, order_, cell_of_, parent_;
  /// Per grid entry: the largest radius of its drops, and of its active drops (or kNoRadius).
  std::vector<double> reach_all_m_, reach_active_m_;
  std::vector<std::uint8_t> entry_active_, folded_;
};

}  // namespace rivulet::sim
