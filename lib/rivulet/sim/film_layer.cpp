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

namespace {
/// Whole units for a thickness (rounded to nearest; none for a negative or NaN one).
FilmLayer::Units to_units(double thickness_m) {
  const double u = thickness_m / FilmLayer::kUnit_m + 0.5;
  if (!(u >= 1)) return 0;
  return u >= 4294967295.0 ? 4294967295u : static_cast<FilmLayer::Units>(u);
}
/// a + b, held at the largest count (4.29 mm of water: never reached by a film).
FilmLayer::Units add_held(FilmLayer::Units a, FilmLayer::Units b) {
  return a > 4294967295u - b ? 4294967295u : a + b;
}
}  // namespace

double FilmLayer::at_point(double x_m, double y_m) const {
  if (!(x_m >= 0) || !(y_m >= 0)) return 0.0;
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
    std::fill_n(tile_data(slot), kTileTexels, 0u);
    tile_key_[static_cast<std::size_t>(slot)] = static_cast<std::uint32_t>(tile);
  } else {
    slot = static_cast<std::int32_t>(tile_key_.size());
    tile_key_.push_back(static_cast<std::uint32_t>(tile));
    if (slot % kChunkTiles == 0)
      chunks_.emplace_back(static_cast<std::size_t>(kChunkTiles) * kTileTexels, 0u);
  }
  dir_[tile] = slot;
  return slot;
}

FilmLayer::Units* FilmLayer::texel_for_write(int i, int j) {
  const std::size_t tile = tile_index(i, j);
  std::int32_t slot = dir_[tile];
  if (slot < 0) slot = allocate(tile);
  return tile_data(slot) + texel_in_tile(i, j);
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
  const bool along_x = std::abs(ux) > 1e-12, along_y = std::abs(uy) > 1e-12;
  const double inv_ux = along_x ? 1.0 / ux : 0.0, inv_uy = along_y ? 1.0 / uy : 0.0;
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
    if (along_x) {
      double a = -ry * uy * inv_ux, b = (length - ry * uy) * inv_ux;
      if (a > b) std::swap(a, b);
      lo = std::max(lo, a);
      hi = std::min(hi, b);
    }
    if (along_y) {
      double a = (ry * ux - hw) * inv_uy, b = (ry * ux + hw) * inv_uy;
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

std::size_t FilmLayer::band_runs(double x0, double y0, double x1, double y1, double half_width_m) {
  runs_.clear();
  // begun a texel back, so that where a path turns or jumps (a merge) no row is left out
  const double length = std::hypot(x1 - x0, y1 - y0);
  if (!(length > 0) || !(half_width_m > 0) || cols_ == 0) return 0;
  const double ux = (x1 - x0) / length, uy = (y1 - y0) / length;
  const double bx = x0 - ux * texel_m_, by = y0 - uy * texel_m_;
  std::size_t n = 0;
  for_band(bx, by, x1, y1, half_width_m, [&](int j, int i0, int i1) {
    // offset across the band, s = ry ux - rx uy, over the half-width, at texel i0 and per texel
    const double rx = (i0 + 0.5) * texel_m_ - x0, ry = (j + 0.5) * texel_m_ - y0;
    // along the path, t = rx ux + ry uy = t0 + (i - i0) dt: the texels with t < 0, the one
    // begun back, are a stretch at one end of the run (the start when dt >= 0, else the end)
    const double t0 = rx * ux + ry * uy, dt = ux * texel_m_;
    int back0 = i0, back1 = i0 - 1;  // none
    if (dt >= 0) {
      while (back1 < i1 && t0 + (back1 + 1 - i0) * dt < 0) ++back1;
    } else {
      back0 = i1 + 1, back1 = i1;
      while (back0 > i0 && t0 + (back0 - 1 - i0) * dt < 0) --back0;
    }
    runs_.push_back({j, i0, i1, (ry * ux - rx * uy) / half_width_m, -uy * texel_m_ / half_width_m,
                     back0, back1});
    n += static_cast<std::size_t>(i1 - i0 + 1);
  });
  return n;
}

double FilmLayer::deposit_band(double x0, double y0, double x1, double y1, double half_width_m,
                               double thickness_m, double max_volume_m3) {
  if (!(thickness_m > 0) || !(max_volume_m3 > 0)) return 0;
  const std::size_t n = band_runs(x0, y0, x1, y1, half_width_m);
  if (n == 0) return 0;
  // rounded down where the drop's water limits it, so never more than it holds
  const double limit = max_volume_m3 / (static_cast<double>(n) * texel_area_m2() * kUnit_m);
  const double want = thickness_m / kUnit_m + 0.5;
  const Units add = want < limit            ? to_units(thickness_m)
                    : limit >= 4294967295.0 ? 4294967295u
                                            : static_cast<Units>(limit);
  if (add == 0) return 0;
  std::uint64_t laid = 0;
  for (const Run& r : runs_) {
    for (int i = r.i0; i <= r.i1;) {
      const int tile_end = std::min(r.i1, (i / kTile) * kTile + kTile - 1);
      Units* t = texel_for_write(i, r.j);        // one tile's stretch of the row
      for (int k = 0; k <= tile_end - i; ++k) {  // a film that thick, or what was there
        if (t[k] >= add) continue;
        laid += add - t[k];
        t[k] = add;
      }
      i = tile_end + 1;
    }
  }
  total_units_ += laid;
  return static_cast<double>(laid) * kUnit_m * texel_area_m2();
}

namespace {
/// The share of a ridge's crest at offset s (over the band's half-width) across a band whose
/// half-width is `to_ridge` times the ridge's: 1 - (s to_ridge)^2, 0 outside.
double ridge_weight(double s, double to_ridge) {
  const double r = s * to_ridge;
  return std::max(0.0, 1.0 - r * r);
}
}  // namespace

FilmLayer::Swept FilmLayer::sweep_band(double x0, double y0, double x1, double y1,
                                       double half_width_m, double thickness_m,
                                       double max_volume_m3) {
  Swept out;
  const std::size_t n = band_runs(x0, y0, x1, y1, half_width_m);
  if (n == 0) return out;
  const double want = thickness_m > 0 ? thickness_m / kUnit_m : 0.0;
  const double limit = max_volume_m3 > 0
                           ? max_volume_m3 / (static_cast<double>(n) * texel_area_m2() * kUnit_m)
                           : 0.0;
  // rounded down where the drop's water limits it, so never more than it holds
  const bool held = !(want < limit);
  const double peak = std::min(held ? limit : want, 4294967295.0);
  const Units flat = static_cast<Units>(held ? peak : peak + 0.5);
  std::uint64_t taken = 0, taken_back = 0, laid = 0;
  out.front_texels = n;
  for (const Run& r : runs_) {
    out.front_texels -= static_cast<std::size_t>(std::max(0, r.back1 - r.back0 + 1));
    for (int i = r.i0; i <= r.i1;) {
      const int tile_end = std::min(r.i1, (i / kTile) * kTile + kTile - 1);
      Units* t = peak >= 0.5 ? texel_for_write(i, r.j) : stored_texel(i, r.j);
      const int count = tile_end - i + 1;
      if (t) {  // what of it lies before the segment's start
        for (int k = std::max(i, r.back0); k <= std::min(tile_end, r.back1); ++k) {
          taken_back += t[k - i];
        }
      }
      if (t) {  // one thickness: the loop the compiler vectorises
        for (int k = 0; k < count; ++k) taken += t[k];
        std::fill_n(t, count, flat);
        laid += static_cast<std::uint64_t>(flat) * static_cast<std::uint64_t>(count);
      }
      i = tile_end + 1;
    }
  }
  return book(out, taken, taken_back, laid);
}

FilmLayer::Swept FilmLayer::pass_on_band(double x0, double y0, double x1, double y1,
                                         double half_width_m, double ridge_half_width_m,
                                         double extra_m3) {
  Swept out;
  const std::size_t n = band_runs(x0, y0, x1, y1, half_width_m);
  if (n == 0 || !(ridge_half_width_m > 0)) return out;
  std::uint64_t taken = 0, taken_back = 0;
  out.front_texels = n;
  for (const Run& r : runs_) {  // take it all up
    out.front_texels -= static_cast<std::size_t>(std::max(0, r.back1 - r.back0 + 1));
    for (int i = r.i0; i <= r.i1; ++i) {
      Units* t = stored_texel(i, r.j);
      if (!t || *t == 0) continue;
      taken += *t;
      if (i >= r.back0 && i <= r.back1) taken_back += *t;
      *t = 0;
    }
  }
  // then lay it, and the extra, as the ridge: whole units, rounded down, the rest where the
  // crest is
  const double to_ridge = half_width_m / ridge_half_width_m;
  const double weights = ridge_weights(to_ridge);
  const double extra_units = extra_m3 > 0 ? extra_m3 / (kUnit_m * texel_area_m2()) : 0.0;
  const double total = static_cast<double>(taken) + std::floor(extra_units);
  const double peak = weights > 0 ? total / weights : 0.0;
  std::uint64_t laid = 0;
  Units* crest = nullptr;
  double crest_weight = -1;
  for (const Run& r : runs_) {
    for (int i = r.i0; i <= r.i1; ++i) {
      const double w = ridge_weight(r.s0 + (i - r.i0) * r.ds, to_ridge);
      if (!(w > 0)) continue;
      Units* t = texel_for_write(i, r.j);
      const Units a = static_cast<Units>(std::min(peak * w, 4294967295.0 - *t));
      *t += a;
      laid += a;
      if (w > crest_weight) crest = t, crest_weight = w;
    }
  }
  const std::uint64_t owed = static_cast<std::uint64_t>(total) -
                             std::min<std::uint64_t>(laid, static_cast<std::uint64_t>(total));
  if (crest && owed > 0 && *crest <= 4294967295u - owed) {
    *crest += static_cast<Units>(owed);
    laid += owed;
  }
  return book(out, taken, taken_back, laid);
}

FilmLayer::Swept FilmLayer::book(Swept out, std::uint64_t taken, std::uint64_t taken_back,
                                 std::uint64_t laid) {
  total_units_ = total_units_ + laid - taken;
  const double unit_m3 = kUnit_m * texel_area_m2();
  out.taken_m3 = static_cast<double>(taken) * unit_m3;
  out.taken_back_m3 = static_cast<double>(taken_back) * unit_m3;
  out.laid_m3 = static_cast<double>(laid) * unit_m3;
  return out;
}

double FilmLayer::ridge_weights(double to_ridge) const {
  double sum = 0;
  for (const Run& r : runs_) {
    for (int i = r.i0; i <= r.i1; ++i) sum += ridge_weight(r.s0 + (i - r.i0) * r.ds, to_ridge);
  }
  return sum;
}

double FilmLayer::add_at(double x_m, double y_m, double volume_m3) {
  if (cols_ == 0 || !(x_m >= 0) || !(y_m >= 0) || !(volume_m3 > 0)) return 0;
  const int i = static_cast<int>(x_m * inv_texel_), j = static_cast<int>(y_m * inv_texel_);
  if (i >= cols_ || j >= rows_) return 0;
  Units& t = *texel_for_write(i, j);
  const Units after = add_held(t, to_units(volume_m3 / texel_area_m2()));
  const std::uint64_t added = after - t;
  t = after;
  total_units_ += added;
  return static_cast<double>(added) * kUnit_m * texel_area_m2();
}

double FilmLayer::add_everywhere(double thickness_m) {
  const Units add = to_units(thickness_m);
  if (add == 0) return 0;
  std::uint64_t added = 0;
  for (int j = 0; j < rows_; ++j) {
    for (int i = 0; i < cols_; ++i) {
      Units& t = *texel_for_write(i, j);
      const Units after = add_held(t, add);
      added += after - t;
      t = after;
    }
  }
  total_units_ += added;
  return static_cast<double>(added) * kUnit_m * texel_area_m2();
}

double FilmLayer::evaporate(double loss_m, double thin_m, std::vector<std::size_t>* thin) {
  if (thin) thin->clear();
  const Units loss = to_units(loss_m), thin_units = to_units(thin_m);
  if (loss == 0 && !(thin && thin_units > 0)) return 0;
  std::uint64_t lost = 0;
  for (std::size_t tile = 0; tile < dir_.size(); ++tile) {
    const std::int32_t slot = dir_[tile];
    if (slot < 0) continue;
    Units* t = tile_data(slot);
    std::uint64_t before_sum = 0, after_sum = 0;
    Units peak = 0;
    for (int k = 0; k < kTileTexels; ++k) {  // integer arithmetic: the compiler vectorises it
      const Units before = t[k];
      const Units after = before > loss ? before - loss : 0u;
      before_sum += before;
      after_sum += after;
      peak = std::max(peak, after);
      t[k] = after;
    }
    lost += before_sum - after_sum;
    if (peak == 0) {
      dir_[tile] = -1;
      free_.push_back(slot);
    } else if (thin && peak < thin_units) {
      thin->push_back(tile);
    }
  }
  total_units_ -= lost;
  return static_cast<double>(lost) * kUnit_m * texel_area_m2();
}

double FilmLayer::summed_volume_m3() const {
  std::uint64_t sum = 0;
  for (const std::int32_t slot : dir_) {
    if (slot < 0) continue;
    const Units* t = tile_data(slot);
    for (int k = 0; k < kTileTexels; ++k) sum += t[k];
  }
  return static_cast<double>(sum) * kUnit_m * texel_area_m2();
}

std::size_t FilmLayer::wet_texels() const {
  std::size_t n = 0;
  for (const std::int32_t slot : dir_) {
    if (slot < 0) continue;
    const Units* t = tile_data(slot);
    for (int k = 0; k < kTileTexels; ++k) n += t[k] > 0 ? 1 : 0;
  }
  return n;
}

std::size_t FilmLayer::memory_bytes() const {
  return chunks_.size() * kChunkTiles * kTileTexels * sizeof(Units) +
         dir_.capacity() * sizeof(std::int32_t) + tile_key_.capacity() * sizeof(std::uint32_t) +
         free_.capacity() * sizeof(std::int32_t);
}

std::vector<FilmLayer::Tile> FilmLayer::tiles() const {
  std::vector<Tile> out;
  for (std::size_t tile = 0; tile < dir_.size(); ++tile) {
    const std::int32_t slot = dir_[tile];
    if (slot < 0) continue;
    out.push_back({static_cast<std::int32_t>(tile % tile_cols_),
                   static_cast<std::int32_t>(tile / tile_cols_), tile_data(slot)});
  }
  return out;
}

FilmLayer::Tile FilmLayer::tile(std::size_t index) const {
  const std::int32_t slot = dir_[index];
  return {static_cast<std::int32_t>(index % tile_cols_),
          static_cast<std::int32_t>(index / tile_cols_), slot < 0 ? nullptr : tile_data(slot)};
}

void FilmLayer::set_tile(std::int32_t tile_col, std::int32_t tile_row, const Units* texels) {
  const std::size_t tile = static_cast<std::size_t>(tile_row) * tile_cols_ + tile_col;
  std::int32_t slot = dir_[tile];
  if (slot < 0) slot = allocate(tile);
  Units* t = tile_data(slot);
  for (int k = 0; k < kTileTexels; ++k) {
    total_units_ += texels[k];
    total_units_ -= t[k];
    t[k] = texels[k];
  }
}

double FilmLayer::clear_tile(std::int32_t tile_col, std::int32_t tile_row) {
  const std::size_t tile = static_cast<std::size_t>(tile_row) * tile_cols_ + tile_col;
  const std::int32_t slot = dir_[tile];
  if (slot < 0) return 0;
  const Units* t = tile_data(slot);
  std::uint64_t sum = 0;
  for (int k = 0; k < kTileTexels; ++k) sum += t[k];
  dir_[tile] = -1;
  free_.push_back(slot);
  total_units_ -= sum;
  return static_cast<double>(sum) * kUnit_m * texel_area_m2();
}

}  // namespace rivulet::sim
