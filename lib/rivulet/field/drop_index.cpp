// Uniform-grid binning of drops' discs of influence (DESIGN.md "Simulation model", step 7: a grid
// hash instead of the thesis's O(N^2) loops).
#include "rivulet/field/drop_index.h"

#include <algorithm>
#include <cmath>

namespace rivulet::field {

namespace {
constexpr double kMaxCells = 1 << 22;

bool usable(const Disc& d) {
  return d.radius_m > 0 && std::isfinite(d.x_m) && std::isfinite(d.y_m) &&
         std::isfinite(d.radius_m);
}
}  // namespace

DropIndex::DropIndex(const std::vector<Disc>& discs, double cell_m) {
  std::size_t n = 0;
  for (const Disc& d : discs) n += usable(d) ? 1 : 0;
  if (n == 0) return;
  x0_ = y0_ = HUGE_VAL;
  x1_ = y1_ = -HUGE_VAL;
  double sum_radius = 0;
  for (const Disc& d : discs) {
    if (!usable(d)) continue;
    x0_ = std::min(x0_, d.x_m - d.radius_m);
    y0_ = std::min(y0_, d.y_m - d.radius_m);
    x1_ = std::max(x1_, d.x_m + d.radius_m);
    y1_ = std::max(y1_, d.y_m + d.radius_m);
    sum_radius += d.radius_m;
  }
  const double span_x = std::max(x1_ - x0_, 1e-9), span_y = std::max(y1_ - y0_, 1e-9);
  if (cell_m <= 0) {
    // About two mean diameters, but no more cells than a few per drop.
    const double by_size = 4.0 * sum_radius / static_cast<double>(n);
    const double by_count = std::sqrt(span_x * span_y / (4.0 * static_cast<double>(n)));
    cell_m = std::max(by_size, by_count);
  }
  cell_m = std::max(cell_m, std::sqrt(span_x * span_y / kMaxCells));
  cell_m_ = cell_m;
  inv_cell_ = 1.0 / cell_m;
  cols_ = static_cast<int>(std::floor(span_x / cell_m)) + 1;
  rows_ = static_cast<int>(std::floor(span_y / cell_m)) + 1;

  const auto cell_range = [&](const Disc& d, int& i0, int& i1, int& j0, int& j1) {
    i0 =
        std::clamp(static_cast<int>(std::floor((d.x_m - d.radius_m - x0_) / cell_m)), 0, cols_ - 1);
    i1 =
        std::clamp(static_cast<int>(std::floor((d.x_m + d.radius_m - x0_) / cell_m)), 0, cols_ - 1);
    j0 =
        std::clamp(static_cast<int>(std::floor((d.y_m - d.radius_m - y0_) / cell_m)), 0, rows_ - 1);
    j1 =
        std::clamp(static_cast<int>(std::floor((d.y_m + d.radius_m - y0_) / cell_m)), 0, rows_ - 1);
  };
  std::vector<std::uint32_t> count(static_cast<std::size_t>(cols_) * rows_ + 1, 0);
  for (const Disc& d : discs) {
    if (!usable(d)) continue;
    int i0, i1, j0, j1;
    cell_range(d, i0, i1, j0, j1);
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i) ++count[static_cast<std::size_t>(j) * cols_ + i + 1];
  }
  for (std::size_t c = 1; c < count.size(); ++c) count[c] += count[c - 1];
  start_ = count;
  drops_.resize(count.back());
  for (std::size_t k = 0; k < discs.size(); ++k) {
    if (!usable(discs[k])) continue;
    int i0, i1, j0, j1;
    cell_range(discs[k], i0, i1, j0, j1);
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i)
        drops_[count[static_cast<std::size_t>(j) * cols_ + i]++] = static_cast<std::uint32_t>(k);
  }
}

std::pair<const std::uint32_t*, const std::uint32_t*> DropIndex::candidates(double x_m,
                                                                            double y_m) const {
  if (cols_ == 0 || x_m < x0_ || y_m < y0_ || x_m > x1_ || y_m > y1_) return {nullptr, nullptr};
  const int i = std::min(static_cast<int>((x_m - x0_) * inv_cell_), cols_ - 1);
  const int j = std::min(static_cast<int>((y_m - y0_) * inv_cell_), rows_ - 1);
  const std::size_t c = static_cast<std::size_t>(j) * cols_ + i;
  return {drops_.data() + start_[c], drops_.data() + start_[c + 1]};
}

}  // namespace rivulet::field
