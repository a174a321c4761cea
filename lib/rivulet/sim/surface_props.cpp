// Local surface properties from the affinity map (thesis 10.1, 16.3.1, Algorithm 5).
#include "rivulet/sim/surface_props.h"

#include <algorithm>
#include <cmath>

#include "rivulet/core/rng.h"
#include "rivulet/sim/constants.h"
#include "rivulet/sim/evaporation.h"
#include "rivulet/sim/pearling.h"

namespace rivulet::sim {

namespace {
constexpr double kDeg = kPi / 180.0;
constexpr int kMaxTexels = 512;
}  // namespace

SurfaceProps surface_props(const SurfaceParams& s, double affinity) {
  SurfaceProps p;
  p.affinity = affinity;
  p.factor = affinity / kReferenceAffinity;
  const double adv = s.advancing_deg * kDeg;
  const double hysteresis = (s.advancing_deg - s.receding_deg) * kDeg * std::sqrt(p.factor);
  p.advancing_rad = adv;
  p.receding_rad = std::clamp(adv - hysteresis, 0.5 * kDeg, adv);
  p.mean_rad = 0.5 * (p.advancing_rad + p.receding_rad);
  p.cos_difference = std::cos(p.receding_rad) - std::cos(p.advancing_rad);
  p.sin_mean = std::sin(p.mean_rad);
  const double t = std::tan(0.5 * p.mean_rad);
  p.cap_k = 6.0 / (kPi * t * (3.0 + t * t));
  p.tan_half = t;
  p.sin_half = std::sin(0.5 * p.mean_rad);
  p.evap_shape = hu_larson_shape(p.mean_rad);
  p.pearl_speed_m_s = pearling_speed_m_s(p.receding_rad);
  p.shape = shape_angles(p.advancing_rad, p.receding_rad, p.mean_rad);
  return p;
}

double affinity_code(double map_value) {
  return std::max(1.0, map_value * 255.0);
}

Map2D gradient_map(AffinityGradient g, double from, double to) {
  Map2D m;
  m.width = m.height = 256;
  m.values.resize(256 * 256);
  for (int j = 0; j < 256; ++j) {  // row 0 = top
    for (int i = 0; i < 256; ++i) {
      double t = 0;
      if (g == AffinityGradient::Diagonal) t = (i + j) / 510.0;
      if (g == AffinityGradient::Vertical) t = j / 255.0;
      if (g == AffinityGradient::Horizontal) t = i / 255.0;
      m.values[static_cast<std::size_t>(j) * 256 + i] =
          static_cast<float>((from + (to - from) * t) / 255.0);
    }
  }
  return m;
}

SurfaceField::SurfaceField(const SimParams& params, const Map2D& map_in, const SurfaceGrid& grid)
    : width_m_(params.pane.width_m), height_m_(params.pane.height_m) {
  const SurfaceParams& s = params.surface;
  Map2D generated;
  const Map2D* map = &map_in;
  if (map_in.empty() && s.gradient != AffinityGradient::None) {
    generated = gradient_map(s.gradient, s.gradient_from, s.gradient_to);
    map = &generated;
  }
  if (map->empty()) {
    cols_ = grid.cols;
    rows_ = grid.rows;
  } else {
    cols_ = std::min(map->width, kMaxTexels);
    rows_ = std::min(map->height, kMaxTexels);
  }
  inv_texel_w_ = cols_ / width_m_;
  inv_texel_h_ = rows_ / height_m_;
  // Heterogeneity: one seeded factor per coarse grid cell, 1 + h * uniform(-1, 1).
  std::vector<double> cell_factor(static_cast<std::size_t>(grid.cols) * grid.rows, 1.0);
  for (std::size_t c = 0; c < cell_factor.size(); ++c) {
    core::Rng rng({params.seed, 0, 0, c, core::RngPurpose::Noise});
    cell_factor[c] = std::max(0.0, 1.0 + s.heterogeneity * rng.uniform(-1.0, 1.0));
  }
  props_.assign(static_cast<std::size_t>(cols_) * rows_, SurfaceProps{});
  for (int j = 0; j < rows_; ++j) {
    const double y = (j + 0.5) / rows_ * height_m_;
    for (int i = 0; i < cols_; ++i) {
      const double x = (i + 0.5) / cols_ * width_m_;
      const double code =
          map->empty() ? s.neutral_code : affinity_code(map->sample(x / width_m_, y / height_m_));
      const double affinity =
          s.aff / code * cell_factor[grid.index(grid.col_of(x), grid.row_of(y))];
      props_[static_cast<std::size_t>(j) * cols_ + i] = surface_props(s, affinity);
    }
  }
}

double SurfaceField::affinity_smooth(double x_m, double y_m) const {
  const double u = std::clamp(x_m * inv_texel_w_ - 0.5, 0.0, cols_ - 1.0);
  const double v = std::clamp(y_m * inv_texel_h_ - 0.5, 0.0, rows_ - 1.0);
  const int i0 = std::min(static_cast<int>(u), cols_ - 1),
            j0 = std::min(static_cast<int>(v), rows_ - 1);
  const int i1 = std::min(i0 + 1, cols_ - 1), j1 = std::min(j0 + 1, rows_ - 1);
  const double fu = u - i0, fv = v - j0;
  const auto aff = [&](int i, int j) {
    return props_[static_cast<std::size_t>(j) * cols_ + i].affinity;
  };
  // a + t (b - a) is exactly a when b == a: uniform glass reads the same everywhere
  const double bottom = aff(i0, j0) + fu * (aff(i1, j0) - aff(i0, j0));
  const double top = aff(i0, j1) + fu * (aff(i1, j1) - aff(i0, j1));
  return bottom + fv * (top - bottom);
}

void SurfaceField::fill_grid_affinity(SurfaceGrid& grid) const {
  std::vector<double> sum(grid.affinity.size(), 0.0);
  std::vector<int> count(grid.affinity.size(), 0);
  for (int j = 0; j < rows_; ++j) {
    const double y = (j + 0.5) / rows_ * height_m_;
    for (int i = 0; i < cols_; ++i) {
      const double x = (i + 0.5) / cols_ * width_m_;
      const std::size_t c = grid.index(grid.col_of(x), grid.row_of(y));
      sum[c] += props_[static_cast<std::size_t>(j) * cols_ + i].affinity;
      ++count[c];
    }
  }
  for (int j = 0; j < grid.rows; ++j) {
    for (int i = 0; i < grid.cols; ++i) {
      const std::size_t c = grid.index(i, j);
      grid.affinity[c] =
          count[c] ? sum[c] / count[c]
                   : at((i + 0.5) * grid.cell_width_m(), (j + 0.5) * grid.cell_height_m()).affinity;
    }
  }
}

}  // namespace rivulet::sim
