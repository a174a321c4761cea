// Merging (thesis Algorithm 1, 13.2) with a uniform grid hash instead of the all-pairs loop.
#include "rivulet/sim/merge.h"

#include <algorithm>
#include <cmath>

namespace rivulet::sim {

void merge_pair(Droplet& into, const Droplet& from) {
  const double v = into.volume_m3 + from.volume_m3;
  const double wi = into.volume_m3 / v, wf = from.volume_m3 / v;
  into.x_m = wi * into.x_m + wf * from.x_m;
  into.y_m = wi * into.y_m + wf * from.y_m;
  into.vx_m_s = (into.volume_m3 * into.vx_m_s + from.volume_m3 * from.vx_m_s) / v;
  into.vy_m_s = (into.volume_m3 * into.vy_m_s + from.volume_m3 * from.vy_m_s) / v;
  if (from.volume_m3 > into.volume_m3) {
    into.id = from.id;
    into.age_s = from.age_s;
    into.contact_angle_rad = from.contact_angle_rad;
  }
  into.volume_m3 = v;
  into.moving = into.moving || from.moving || into.vx_m_s != 0.0 || into.vy_m_s != 0.0;
}

std::uint32_t MergeGrid::find(std::uint32_t i) {
  while (parent_[i] != i) {
    parent_[i] = parent_[parent_[i]];
    i = parent_[i];
  }
  return i;
}

std::size_t MergeGrid::merge(std::vector<Droplet>& drops, std::vector<double>& radius,
                             std::vector<std::uint8_t>& active, std::vector<std::uint8_t>& alive,
                             double pane_w, double pane_h) {
  const std::size_t n = drops.size();
  if (n < 2) return 0;
  double r_max = 0;
  bool any_active = false;
  for (std::size_t i = 0; i < n; ++i) {
    if (!alive[i]) continue;
    r_max = std::max(r_max, radius[i]);
    any_active = any_active || active[i];
  }
  if (!any_active || r_max <= 0) return 0;
  // Cells at least 2 r_max wide, and no more cells than about 2 per drop.
  const double cell =
      std::max(2.0 * r_max, std::sqrt(pane_w * pane_h / (2.0 * static_cast<double>(n))));
  const int cols = std::max(1, static_cast<int>(std::ceil(pane_w / cell)));
  const int rows = std::max(1, static_cast<int>(std::ceil(pane_h / cell)));
  const double inv = 1.0 / cell;
  const std::size_t n_cells = static_cast<std::size_t>(cols) * rows;

  cell_start_.assign(n_cells + 1, 0);
  cell_of_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const int ci = std::clamp(static_cast<int>(drops[i].x_m * inv), 0, cols - 1);
    const int cj = std::clamp(static_cast<int>(drops[i].y_m * inv), 0, rows - 1);
    cell_of_[i] = static_cast<std::uint32_t>(cj * cols + ci);
    if (alive[i]) ++cell_start_[cell_of_[i] + 1];
  }
  for (std::size_t c = 0; c < n_cells; ++c) cell_start_[c + 1] += cell_start_[c];
  order_.resize(cell_start_[n_cells]);
  {
    // counting sort, stable in index order
    std::vector<std::uint32_t>& fill = parent_;
    fill.assign(cell_start_.begin(), cell_start_.end() - 1);
    for (std::size_t i = 0; i < n; ++i) {
      if (alive[i]) order_[fill[cell_of_[i]]++] = static_cast<std::uint32_t>(i);
    }
  }

  pairs_.clear();
  for (std::size_t i = 0; i < n; ++i) {
    if (!alive[i] || !active[i]) continue;
    const Droplet& di = drops[i];
    const int ci = static_cast<int>(cell_of_[i] % cols), cj = static_cast<int>(cell_of_[i] / cols);
    for (int nj = std::max(0, cj - 1); nj <= std::min(rows - 1, cj + 1); ++nj) {
      for (int ni = std::max(0, ci - 1); ni <= std::min(cols - 1, ci + 1); ++ni) {
        const std::size_t c = static_cast<std::size_t>(nj) * cols + ni;
        for (std::uint32_t k = cell_start_[c]; k < cell_start_[c + 1]; ++k) {
          const std::uint32_t j = order_[k];
          if (j == i || (active[j] && j < i)) continue;  // each pair once
          const double dx = drops[j].x_m - di.x_m, dy = drops[j].y_m - di.y_m;
          const double reach = radius[i] + radius[j];
          if (dx * dx + dy * dy < reach * reach) {
            pairs_.push_back(static_cast<std::uint32_t>(i));
            pairs_.push_back(j);
          }
        }
      }
    }
  }
  if (pairs_.empty()) {
    std::fill(active.begin(), active.end(), 0);
    return 0;
  }

  // Groups by union-find; the root is the member of largest volume (ties: lowest index).
  parent_.resize(n);
  for (std::size_t i = 0; i < n; ++i) parent_[i] = static_cast<std::uint32_t>(i);
  auto better = [&](std::uint32_t a, std::uint32_t b) {
    return drops[a].volume_m3 > drops[b].volume_m3 ||
           (drops[a].volume_m3 == drops[b].volume_m3 && a < b);
  };
  for (std::size_t p = 0; p < pairs_.size(); p += 2) {
    std::uint32_t a = find(pairs_[p]), b = find(pairs_[p + 1]);
    if (a == b) continue;
    if (better(b, a)) std::swap(a, b);
    parent_[b] = a;
  }
  std::fill(active.begin(), active.end(), 0);
  std::size_t merged = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (!alive[i]) continue;
    const std::uint32_t root = find(static_cast<std::uint32_t>(i));
    if (root == i) continue;
    merge_pair(drops[root], drops[i]);
    alive[i] = 0;
    active[root] = 1;
    ++merged;
  }
  return merged;
}

}  // namespace rivulet::sim
