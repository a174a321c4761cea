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
    into.fed_m3 = from.fed_m3;
    into.took_m2 = from.took_m2;
    into.age_s = from.age_s;
    into.contact_angle_rad = from.contact_angle_rad;
  }
  into.volume_m3 = v;
  into.moving = into.moving || from.moving || into.vx_m_s != 0.0 || into.vy_m_s != 0.0;
}

namespace {

constexpr double kNoRadius = -1e300;        // no active drop in a grid entry
constexpr std::uint32_t kCrowdedCell = 16;  // cells holding more drops are checked for coincidence
// a drop under this share of the other's volume is swept up: the larger keeps its shape, and
// the smaller is water it is fed (rivulet.h)
constexpr double kStretchRatio = 0.2;

}  // namespace

std::uint32_t MergeGrid::find(std::uint32_t i) {
  while (parent_[i] != i) {
    parent_[i] = parent_[parent_[i]];
    i = parent_[i];
  }
  return i;
}

void MergeGrid::unite(const std::vector<Droplet>& drops, std::uint32_t a, std::uint32_t b) {
  a = find(a);
  b = find(b);
  if (a == b) return;
  const bool b_better = drops[b].volume_m3 > drops[a].volume_m3 ||
                        (drops[b].volume_m3 == drops[a].volume_m3 && b < a);
  if (b_better) std::swap(a, b);
  parent_[b] = a;
}

std::size_t MergeGrid::scratch_bytes() const {
  return (cell_start_.capacity() + order_.capacity() + cell_of_.capacity() + parent_.capacity()) *
             sizeof(std::uint32_t) +
         (reach_all_m_.capacity() + reach_active_m_.capacity()) * sizeof(double) +
         entry_active_.capacity() + folded_.capacity();
}

void MergeGrid::fold_coincident(const std::vector<Droplet>& drops, std::size_t n_cells) {
  std::uint32_t write = 0;
  for (std::size_t c = 0; c < n_cells; ++c) {
    const std::uint32_t begin = cell_start_[c], end = cell_start_[c + 1];
    if (end - begin > kCrowdedCell) {
      auto same_point_then_index = [&](std::uint32_t a, std::uint32_t b) {
        if (drops[a].x_m != drops[b].x_m) return drops[a].x_m < drops[b].x_m;
        if (drops[a].y_m != drops[b].y_m) return drops[a].y_m < drops[b].y_m;
        return a < b;
      };
      std::sort(order_.begin() + begin, order_.begin() + end, same_point_then_index);
      for (std::uint32_t run = begin; run < end;) {
        std::uint32_t last = run + 1;
        bool any_active = entry_active_[order_[run]] != 0;
        while (last < end && drops[order_[last]].x_m == drops[order_[run]].x_m &&
               drops[order_[last]].y_m == drops[order_[run]].y_m) {
          any_active = any_active || entry_active_[order_[last]];
          ++last;
        }
        // Discs at one point all overlap; with an active member they are one group (two resting
        // drops are not checked, as everywhere).
        if (any_active) {
          const std::uint32_t head = order_[run];
          for (std::uint32_t k = run + 1; k < last; ++k) {
            const std::uint32_t i = order_[k];
            unite(drops, head, i);
            reach_all_m_[head] = std::max(reach_all_m_[head], reach_all_m_[i]);
            reach_active_m_[head] = std::max(reach_active_m_[head], reach_active_m_[i]);
            folded_[i] = 1;
          }
          entry_active_[head] = 1;
        }
        run = last;
      }
    }
    cell_start_[c] = write;  // the cell's entries, folded ones left out, packed to the front
    for (std::uint32_t k = begin; k < end; ++k) {
      if (!folded_[order_[k]]) order_[write++] = order_[k];
    }
  }
  cell_start_[n_cells] = write;
}

bool MergeGrid::unite_touching(const std::vector<Droplet>& drops, int cols, int rows) {
  bool any = false;
  const std::size_t n = drops.size();
  for (std::size_t i = 0; i < n; ++i) {
    if (!entry_active_[i] || folded_[i]) continue;
    const Droplet& di = drops[i];
    const int ci = static_cast<int>(cell_of_[i] % cols), cj = static_cast<int>(cell_of_[i] / cols);
    for (int nj = std::max(0, cj - 1); nj <= std::min(rows - 1, cj + 1); ++nj) {
      for (int ni = std::max(0, ci - 1); ni <= std::min(cols - 1, ci + 1); ++ni) {
        const std::size_t c = static_cast<std::size_t>(nj) * cols + ni;
        for (std::uint32_t k = cell_start_[c]; k < cell_start_[c + 1]; ++k) {
          const std::uint32_t j = order_[k];
          if (j == i || (entry_active_[j] && j < i)) continue;  // each pair once
          const double dx = drops[j].x_m - di.x_m, dy = drops[j].y_m - di.y_m;
          // Touching where some member of one entry, active, overlaps some member of the other.
          const double reach =
              std::max(reach_active_m_[i] + reach_all_m_[j], reach_all_m_[i] + reach_active_m_[j]);
          if (reach > 0 && dx * dx + dy * dy < reach * reach) {
            unite(drops, static_cast<std::uint32_t>(i), j);
            any = true;
          }
        }
      }
    }
  }
  return any;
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

  parent_.resize(n);
  reach_all_m_.resize(n);
  reach_active_m_.resize(n);
  entry_active_.assign(n, 0);
  folded_.assign(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    parent_[i] = static_cast<std::uint32_t>(i);
    reach_all_m_[i] = radius[i];
    reach_active_m_[i] = active[i] ? radius[i] : kNoRadius;
    entry_active_[i] = alive[i] && active[i];
  }
  fold_coincident(drops, n_cells);
  const bool folded_any = std::find(folded_.begin(), folded_.end(), 1) != folded_.end();
  if (!unite_touching(drops, cols, rows) && !folded_any) {
    std::fill(active.begin(), active.end(), 0);
    return 0;
  }

  std::fill(active.begin(), active.end(), 0);
  std::size_t merged = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (!alive[i]) continue;
    const std::uint32_t root = find(static_cast<std::uint32_t>(i));
    if (root == i) continue;
    Droplet& into = drops[root];
    const Droplet& from = drops[i];
    const double a1 = radius[root], a2 = radius[i];
    const double small = std::min(into.volume_m3, from.volume_m3);
    const double large = std::max(into.volume_m3, from.volume_m3);
    // comparable drops join into one stretched footprint that relaxes (contact_line.h); a drop
    // sweeping up a much smaller one keeps its own shape
    const bool stretch = small > kStretchRatio * large;
    const ContactLine joined = stretch
                                   ? merged_shape(from.x_m - into.x_m, from.y_m - into.y_m, a1, a2,
                                                  std::cbrt(a1 * a1 * a1 + a2 * a2 * a2))
                                   : (from.volume_m3 > into.volume_m3 ? from.shape : into.shape);
    merge_pair(into, from);
    if (!stretch) into.fed_m3 += small;
    into.shape = joined;
    alive[i] = 0;
    active[root] = 1;
    ++merged;
  }
  return merged;
}

}  // namespace rivulet::sim
