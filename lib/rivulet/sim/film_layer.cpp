// The sparse fine water film (film_layer.h).
#include "rivulet/sim/film_layer.h"

#include <algorithm>
#include <cmath>

namespace rivulet::sim {

FilmLayer::FilmLayer(double width_m, double height_m, double texel_m)
    : width_m_(width_m), height_m_(height_m), texel_m_(texel_m), inv_texel_(1.0 / texel_m) {
  cols_ = std::max(1, static_cast<int>(std::ceil(width_m / texel_m - 1e-9)));
  rows_ = std::max(1, static_cast<int>(std::ceil(height_m / texel_m - 1e-9)));
  tile_cols_ = (cols_ + kTile - 1) / kTile;
  tile_rows_ = (rows_ + kTile - 1) / kTile;
  dir_.assign(static_cast<std::size_t>(tile_cols_) * tile_rows_, -1);
}

float FilmLayer::at_point(double x_m, double y_m) const {
  if (!(x_m >= 0) || !(y_m >= 0)) return 0.0f;
  return at(static_cast<int>(x_m * inv_texel_), static_cast<int>(y_m * inv_texel_));
}

double FilmLayer::sample(double x_m, double y_m, double* d_dx, double* d_dy) const {
  // between texel centres; beyond the outermost centres the edge texels hold
  double u = x_m * inv_texel_ - 0.5, v = y_m * inv_texel_ - 0.5;
  double du = inv_texel_, dv = inv_texel_;
  if (u <= 0) u = 0, du = 0;
  if (u >= cols_ - 1) u = cols_ - 1, du = 0;
  if (v <= 0) v = 0, dv = 0;
  if (v >= rows_ - 1) v = rows_ - 1, dv = 0;
  const int i0 = static_cast<int>(u), j0 = static_cast<int>(v);
  const double tu = u - i0, tv = v - j0;
  const int i1 = std::min(i0 + 1, cols_ - 1), j1 = std::min(j0 + 1, rows_ - 1);
  const double f00 = at(i0, j0), f10 = at(i1, j0), f01 = at(i0, j1), f11 = at(i1, j1);
  const double bottom = f00 + (f10 - f00) * tu, top = f01 + (f11 - f01) * tu;
  if (d_dx) *d_dx = ((f10 - f00) * (1 - tv) + (f11 - f01) * tv) * du;
  if (d_dy) *d_dy = (top - bottom) * dv;
  return bottom + (top - bottom) * tv;
}

std::int32_t FilmLayer::allocate(std::size_t tile) {
  std::int32_t slot;
  if (!free_.empty()) {
    slot = free_.back();
    free_.pop_back();
    std::fill_n(data_.begin() + static_cast<std::ptrdiff_t>(slot) * kTileTexels, kTileTexels, 0.0f);
    tile_key_[static_cast<std::size_t>(slot)] = static_cast<std::uint32_t>(tile);
  } else {
    slot = static_cast<std::int32_t>(tile_key_.size());
    tile_key_.push_back(static_cast<std::uint32_t>(tile));
    if (data_.size() + kTileTexels > data_.capacity()) {  // grow by an eighth, not double
      data_.reserve(data_.capacity() +
                    std::max<std::size_t>(data_.capacity() / 8, 64 * kTileTexels));
    }
    data_.resize(data_.size() + kTileTexels, 0.0f);
  }
  dir_[tile] = slot;
  return slot;
}

std::size_t FilmLayer::texel_for_write(int i, int j) {
  const std::size_t tile = tile_index(i, j);
  std::int32_t slot = dir_[tile];
  if (slot < 0) slot = allocate(tile);
  return texel_offset(slot, i, j);
}

template <class F>
void FilmLayer::for_band(double x0, double y0, double x1, double y1, double half_width_m,
                         F&& f) const {
  const double dx = x1 - x0, dy = y1 - y0;
  const double length = std::sqrt(dx * dx + dy * dy);
  if (!(length > 0) || !(half_width_m > 0) || !std::isfinite(length)) return;
  const double ux = dx / length, uy = dy / length;
  const double hw = half_width_m;
  const double ex = std::abs(uy) * hw, ey = std::abs(ux) * hw;  // the band's half-extent across
  const double y_lo = std::min(y0, y1) - ey, y_hi = std::max(y0, y1) + ey;
  const int j_begin = std::max(0, static_cast<int>(std::ceil(y_lo * inv_texel_ - 0.5)));
  const int j_end = std::min(rows_ - 1, static_cast<int>(std::floor(y_hi * inv_texel_ - 0.5)));
  const double x_lo_box = std::min(x0, x1) - ex, x_hi_box = std::max(x0, x1) + ex;
  for (int j = j_begin; j <= j_end; ++j) {
    const double ry = (j + 0.5) * texel_m_ - y0;
    // inside: 0 <= t < L and |s| <= hw, t = rx ux + ry uy, s = ry ux - rx uy (the exact test,
    // applied at the ends of the row's run; the run in between is convex)
    const auto inside = [&](int i) {
      const double rx = (i + 0.5) * texel_m_ - x0;
      const double t = rx * ux + ry * uy, s = ry * ux - rx * uy;
      return t >= 0 && t < length && s >= -hw && s <= hw;
    };
    double lo = x_lo_box - x0, hi = x_hi_box - x0;
    if (std::abs(ux) > 1e-12) {
      double a = -ry * uy / ux, b = (length - ry * uy) / ux;
      if (a > b) std::swap(a, b);
      lo = std::max(lo, a);
      hi = std::min(hi, b);
    }
    if (std::abs(uy) > 1e-12) {
      double a = (ry * ux - hw) / uy, b = (ry * ux + hw) / uy;
      if (a > b) std::swap(a, b);
      lo = std::max(lo, a);
      hi = std::min(hi, b);
    }
    if (lo > hi + texel_m_) continue;
    int i_begin = std::max(0, static_cast<int>(std::ceil((lo + x0) * inv_texel_ - 0.5)));
    int i_end = std::min(cols_ - 1, static_cast<int>(std::floor((hi + x0) * inv_texel_ - 0.5)));
    while (i_begin <= i_end && !inside(i_begin)) ++i_begin;
    while (i_end >= i_begin && !inside(i_end)) --i_end;
    if (i_begin > i_end) {  // rounding may have left out a texel on the edge
      i_begin = std::clamp(i_begin, 0, cols_ - 1);
      if (!inside(i_begin)) continue;
      i_end = i_begin;
    }
    while (i_begin > 0 && inside(i_begin - 1)) --i_begin;
    while (i_end < cols_ - 1 && inside(i_end + 1)) ++i_end;
    f(j, i_begin, i_end);
  }
}

double FilmLayer::deposit_band(double x0, double y0, double x1, double y1, double half_width_m,
                               double thickness_m, double max_volume_m3) {
  if (!(thickness_m > 0) || !(max_volume_m3 > 0) || cols_ == 0) return 0;
  runs_.clear();
  std::size_t n = 0;
  for_band(x0, y0, x1, y1, half_width_m, [&](int j, int i0, int i1) {
    runs_.push_back({j, i0, i1});
    n += static_cast<std::size_t>(i1 - i0 + 1);
  });
  if (n == 0) return 0;
  const double add_m =
      std::min(thickness_m, max_volume_m3 / (static_cast<double>(n) * texel_area_m2()));
  double laid = 0;
  for (const Run& r : runs_) {
    for (int i = r.i0; i <= r.i1;) {
      const int tile_end = std::min(r.i1, (i / kTile) * kTile + kTile - 1);
      const std::size_t at = texel_for_write(i, r.j);  // may move data_: take its offset first
      float* t = data_.data() + at;                    // one tile's stretch of the row
      for (int k = 0; k <= tile_end - i; ++k) {
        const float before = t[k];
        t[k] = static_cast<float>(before + add_m);
        laid += static_cast<double>(t[k]) - static_cast<double>(before);
      }
      i = tile_end + 1;
    }
  }
  laid *= texel_area_m2();
  total_m3_ += laid;
  return laid;
}

double FilmLayer::take_band(double x0, double y0, double x1, double y1, double half_width_m) {
  if (cols_ == 0 || total_m3_ == 0) return 0;
  double taken = 0;
  for_band(x0, y0, x1, y1, half_width_m, [&](int j, int i0, int i1) {
    for (int i = i0; i <= i1;) {
      const int tile_end = std::min(i1, (i / kTile) * kTile + kTile - 1);
      const std::int32_t slot = dir_[tile_index(i, j)];
      if (slot >= 0) {
        float* t = data_.data() + texel_offset(slot, i, j);
        for (int k = 0; k <= tile_end - i; ++k) {
          taken += t[k];
          t[k] = 0.0f;
        }
      }
      i = tile_end + 1;
    }
  });
  taken *= texel_area_m2();
  total_m3_ -= taken;
  return taken;
}

double FilmLayer::add_at(double x_m, double y_m, double volume_m3) {
  if (cols_ == 0 || !(x_m >= 0) || !(y_m >= 0) || !(volume_m3 > 0)) return 0;
  const int i = static_cast<int>(x_m * inv_texel_), j = static_cast<int>(y_m * inv_texel_);
  if (i >= cols_ || j >= rows_) return 0;
  float& t = data_[texel_for_write(i, j)];
  const float before = t;
  t = static_cast<float>(before + volume_m3 / texel_area_m2());
  const double added = (static_cast<double>(t) - before) * texel_area_m2();
  total_m3_ += added;
  return added;
}

double FilmLayer::add_everywhere(double thickness_m) {
  if (!(thickness_m > 0)) return 0;
  double added = 0;
  for (int j = 0; j < rows_; ++j) {
    for (int i = 0; i < cols_; ++i) {
      float& t = data_[texel_for_write(i, j)];
      const float before = t;
      t = static_cast<float>(before + thickness_m);
      added += static_cast<double>(t) - before;
    }
  }
  added *= texel_area_m2();
  total_m3_ += added;
  return added;
}

double FilmLayer::evaporate(double loss_m, float thin_m, std::vector<std::size_t>* thin) {
  if (thin) thin->clear();
  if (!(loss_m > 0) && !(thin && thin_m > 0)) return 0;
  const float loss = loss_m > 0 ? static_cast<float>(loss_m) : 0.0f;
  double lost = 0;
  for (std::size_t tile = 0; tile < dir_.size(); ++tile) {
    const std::int32_t slot = dir_[tile];
    if (slot < 0) continue;
    float* t = data_.data() + static_cast<std::size_t>(slot) * kTileTexels;
    double before_sum = 0, after_sum = 0;
    float peak = 0;
    for (int k = 0; k < kTileTexels; ++k) {
      const float before = t[k];
      const float after = before > loss ? before - loss : 0.0f;
      before_sum += before;
      after_sum += after;
      peak = std::max(peak, after);
      t[k] = after;
    }
    lost += before_sum - after_sum;
    if (peak == 0) {
      dir_[tile] = -1;
      free_.push_back(slot);
    } else if (thin && peak < thin_m) {
      thin->push_back(tile);
    }
  }
  lost *= texel_area_m2();
  total_m3_ -= lost;
  if (free_.size() == tile_key_.size()) total_m3_ = 0;  // dry: no rounding left over
  return lost;
}

double FilmLayer::summed_volume_m3() const {
  double sum = 0;
  for (const std::int32_t slot : dir_) {
    if (slot < 0) continue;
    const float* t = data_.data() + static_cast<std::size_t>(slot) * kTileTexels;
    for (int k = 0; k < kTileTexels; ++k) sum += t[k];
  }
  return sum * texel_area_m2();
}

std::size_t FilmLayer::wet_texels() const {
  std::size_t n = 0;
  for (const std::int32_t slot : dir_) {
    if (slot < 0) continue;
    const float* t = data_.data() + static_cast<std::size_t>(slot) * kTileTexels;
    for (int k = 0; k < kTileTexels; ++k) n += t[k] > 0 ? 1 : 0;
  }
  return n;
}

std::size_t FilmLayer::memory_bytes() const {
  return data_.capacity() * sizeof(float) + dir_.capacity() * sizeof(std::int32_t) +
         tile_key_.capacity() * sizeof(std::uint32_t) + free_.capacity() * sizeof(std::int32_t);
}

std::vector<FilmLayer::Tile> FilmLayer::tiles() const {
  std::vector<Tile> out;
  for (std::size_t tile = 0; tile < dir_.size(); ++tile) {
    const std::int32_t slot = dir_[tile];
    if (slot < 0) continue;
    out.push_back({static_cast<std::int32_t>(tile % tile_cols_),
                   static_cast<std::int32_t>(tile / tile_cols_),
                   data_.data() + static_cast<std::size_t>(slot) * kTileTexels});
  }
  return out;
}

FilmLayer::Tile FilmLayer::tile(std::size_t index) const {
  const std::int32_t slot = dir_[index];
  return {static_cast<std::int32_t>(index % tile_cols_),
          static_cast<std::int32_t>(index / tile_cols_),
          slot < 0 ? nullptr : data_.data() + static_cast<std::size_t>(slot) * kTileTexels};
}

void FilmLayer::set_tile(std::int32_t tile_col, std::int32_t tile_row, const float* texels) {
  const std::size_t tile = static_cast<std::size_t>(tile_row) * tile_cols_ + tile_col;
  std::int32_t slot = dir_[tile];
  if (slot < 0) slot = allocate(tile);
  float* t = data_.data() + static_cast<std::size_t>(slot) * kTileTexels;
  double change = 0;
  for (int k = 0; k < kTileTexels; ++k) {
    change += static_cast<double>(texels[k]) - t[k];
    t[k] = texels[k];
  }
  total_m3_ += change * texel_area_m2();
}

double FilmLayer::clear_tile(std::int32_t tile_col, std::int32_t tile_row) {
  const std::size_t tile = static_cast<std::size_t>(tile_row) * tile_cols_ + tile_col;
  const std::int32_t slot = dir_[tile];
  if (slot < 0) return 0;
  float* t = data_.data() + static_cast<std::size_t>(slot) * kTileTexels;
  double sum = 0;
  for (int k = 0; k < kTileTexels; ++k) sum += t[k];
  dir_[tile] = -1;
  free_.push_back(slot);
  sum *= texel_area_m2();
  total_m3_ -= sum;
  return sum;
}

}  // namespace rivulet::sim
