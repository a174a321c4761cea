/// @file drop_index.h
/// @brief A uniform grid over the pane that lists, per cell, the drops whose discs of influence
/// touch it (the O(N) neighbour structure of DESIGN.md, used here for rasterising): a lookup costs
/// the drops near a point, not all drops.
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

namespace rivulet::field {

/// A disc of influence: centre and radius, in metres.
struct Disc {
  double x_m = 0, y_m = 0, radius_m = 0;
};

class DropIndex {
 public:
  DropIndex() = default;
  /// Bins `discs` (index k of the vector is the drop's index; discs with a radius <= 0 or a
  /// non-finite centre are left out). `cell_m` <= 0 picks a cell size
  /// from the discs' sizes and spread.
  explicit DropIndex(const std::vector<Disc>& discs, double cell_m = 0);

  /// Indices of the drops whose discs may contain (x, y), ascending; pointer range [begin, end).
  std::pair<const std::uint32_t*, const std::uint32_t*> candidates(double x_m, double y_m) const;
  double cell_m() const { return cell_m_; }
  bool empty() const { return cols_ == 0; }
  /// Bounding box of all discs (min_x, min_y, max_x, max_y); all zero when empty.
  double min_x_m() const { return x0_; }
  double min_y_m() const { return y0_; }
  double max_x_m() const { return x1_; }
  double max_y_m() const { return y1_; }

 private:
  double cell_m_ = 0, inv_cell_ = 0, x0_ = 0, y0_ = 0, x1_ = 0, y1_ = 0;
  int cols_ = 0, rows_ = 0;
  std::vector<std::uint32_t> start_;  ///< cols*rows+1 offsets into drops_
  std::vector<std::uint32_t> drops_;
};

}  // namespace rivulet::field
