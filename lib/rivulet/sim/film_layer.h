/// @file film_layer.h
/// @brief The water film on the glass at pixel resolution: the water drops leave behind them
/// (Kaneda's remaining mass, thesis 9.2, laid per unit length of path), rivulets and the fog of
/// condensation, as a thickness (metres) per texel of `texel_m` (<= 0.5 mm).
///
/// Sparse: the pane is cut into tiles of kTile x kTile texels and only tiles that hold water are
/// stored (one 32-bit count of picometres per texel, up to 4.29 mm; 256 bytes a tile, plus 4 bytes
/// of directory per tile of the pane), so memory follows the wet area. A 2-D structure of sim's
/// own: OpenVDB's trees are 3-D and a one-texel-thick film would use one voxel layer of every 8x8x8
/// leaf.
///
/// Texel (i, j) covers x in [i t, (i+1) t), y in [j t, (j+1) t): j = 0 is the BOTTOM row (y up,
/// as the pane). Thicknesses are whole picometres, so every change moves an exact number of them:
/// what a change returns is what the film gained or lost, and the water bookkeeping stays closed.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace rivulet::sim {

class FilmLayer {
 public:
  static constexpr int kTile = 8;
  static constexpr int kTileTexels = kTile * kTile;
  using Units = std::uint32_t;              ///< a texel's thickness in kUnit_m
  static constexpr double kUnit_m = 1e-12;  ///< one picometre

  FilmLayer() = default;
  /// A dry film over a pane of width x height at texels of `texel_m` (the last column and row
  /// may reach past the pane's edge).
  FilmLayer(double width_m, double height_m, double texel_m);

  int cols() const { return cols_; }
  int rows() const { return rows_; }
  double texel_m() const { return texel_m_; }
  double texel_area_m2() const { return texel_m_ * texel_m_; }
  bool empty() const { return cols_ == 0; }

  /// Thickness of texel (i, j) (0 outside the film or where no tile is stored).
  double at(int i, int j) const {
    if (i < 0 || j < 0 || i >= cols_ || j >= rows_) return 0.0;
    const std::int32_t slot = dir_[tile_index(i, j)];
    return slot < 0 ? 0.0 : tile_data(slot)[texel_in_tile(i, j)] * kUnit_m;
  }
  /// Thickness of the texel holding pane point (x, y).
  double at_point(double x_m, double y_m) const;
  /// Thickness interpolated bilinearly between texel centres, and its gradient (1/m).
  double sample(double x_m, double y_m, double* d_dx = nullptr, double* d_dy = nullptr) const;

  /// Makes each texel whose centre lies in the band a segment from (x0, y0) to (x1, y1) sweeps
  /// at half-width `half_width_m` (begun a texel before (x0, y0), so the bands of a turning path
  /// leave no gap) at least `thickness_m` thick, or less where that would lay more than
  /// `max_volume_m3`. Returns the volume laid.
  double deposit_band(double x0, double y0, double x1, double y1, double half_width_m,
                      double thickness_m, double max_volume_m3);
  /// What a sweep moved: the water it took up, the part of that from the texel it began back
  /// (the sweeper's own, laid by its last sweep), and the water it laid (m^3); and the texels
  /// of the band past that texel back.
  struct Swept {
    double taken_m3 = 0, taken_back_m3 = 0, laid_m3 = 0;
    std::size_t front_texels = 0;
  };
  /// A drop's pass over the film in one visit to each texel: takes up the water of every texel
  /// whose centre lies in the band (begun a texel back, as deposit_band) and leaves a film
  /// `thickness_m` thick in its place, or thinner where that would lay more than
  /// `max_volume_m3`.
  Swept sweep_band(double x0, double y0, double x1, double y1, double half_width_m,
                   double thickness_m, double max_volume_m3);
  /// The pass of a drop at the head of a rivulet: takes up the water of the band as sweep_band,
  /// then lays all of it, and `extra_m3` more, as a rivulet's parabolic cross-section (rivulet.h)
  /// `ridge_half_width_m` either side of the band's centre line (so what it takes it passes on).
  Swept pass_on_band(double x0, double y0, double x1, double y1, double half_width_m,
                     double ridge_half_width_m, double extra_m3);
  /// Adds `volume_m3` to the texel holding (x, y); returns the volume added (0 off the film).
  double add_at(double x_m, double y_m, double volume_m3);
  /// Adds a uniform thickness to every texel on the pane; returns the volume added.
  double add_everywhere(double thickness_m);
  /// Thins every texel by `loss_m` (not below 0) and drops tiles left dry; returns the volume
  /// removed. With `thin`, also lists the tiles (directory indices) whose thickest texel is then
  /// below `thin_m`.
  double evaporate(double loss_m, double thin_m = 0, std::vector<std::size_t>* thin = nullptr);

  /// Total water (m^3).
  double volume_m3() const { return static_cast<double>(total_units_) * kUnit_m * texel_area_m2(); }
  /// Total water (m^3) summed over the texels (equal to volume_m3(): a check).
  double summed_volume_m3() const;
  /// Texels holding water, texels stored, and the bytes the film takes (tiles and directory).
  std::size_t wet_texels() const;
  std::size_t stored_texels() const { return (tile_key_.size() - free_.size()) * kTileTexels; }
  std::size_t memory_bytes() const;

  /// A stored tile, for checkpoints and for walking the wet area: its tile column and row and
  /// its texels (row-major, row 0 at the bottom).
  struct Tile {
    std::int32_t tile_col = 0, tile_row = 0;
    const Units* texels = nullptr;
  };
  /// The stored tiles in tile order (row by row from the bottom).
  std::vector<Tile> tiles() const;
  /// The stored tile at directory index `index` (texels null when none is stored there).
  Tile tile(std::size_t index) const;
  /// Replaces tile (tile_col, tile_row) with `texels` (kTileTexels values).
  void set_tile(std::int32_t tile_col, std::int32_t tile_row, const Units* texels);
  int tile_cols() const { return tile_cols_; }
  int tile_rows() const { return tile_rows_; }
  /// Removes tile (tile_col, tile_row) and returns its water (m^3).
  double clear_tile(std::int32_t tile_col, std::int32_t tile_row);

 private:
  std::size_t tile_index(int i, int j) const {
    return static_cast<std::size_t>(j / kTile) * tile_cols_ + i / kTile;
  }
  static int texel_in_tile(int i, int j) { return (j % kTile) * kTile + i % kTile; }
  Units* tile_data(std::int32_t slot) {
    return chunks_[static_cast<std::size_t>(slot / kChunkTiles)].data() +
           static_cast<std::size_t>(slot % kChunkTiles) * kTileTexels;
  }
  const Units* tile_data(std::int32_t slot) const {
    return chunks_[static_cast<std::size_t>(slot / kChunkTiles)].data() +
           static_cast<std::size_t>(slot % kChunkTiles) * kTileTexels;
  }
  /// Texel (i, j), its tile stored first if it was not.
  Units* texel_for_write(int i, int j);
  /// Texel (i, j), or null where no tile is stored.
  Units* stored_texel(int i, int j) {
    const std::int32_t slot = dir_[tile_index(i, j)];
    return slot < 0 ? nullptr : tile_data(slot) + texel_in_tile(i, j);
  }
  /// A sweep's units taken and laid booked into the running total, and into `out` as volumes.
  Swept book(Swept out, std::uint64_t taken, std::uint64_t taken_back, std::uint64_t laid);
  /// The sum of the ridge's shares over the band in runs_ (ridge_weight).
  double ridge_weights(double to_ridge) const;
  std::int32_t allocate(std::size_t tile);
  /// Calls f(j, i0, i1) for each row j whose texels i0..i1 have their centres in the band.
  template <class F>
  void for_band(double x0, double y0, double x1, double y1, double half_width_m, F&& f) const;

  int cols_ = 0, rows_ = 0, tile_cols_ = 0, tile_rows_ = 0;
  double width_m_ = 0, height_m_ = 0, texel_m_ = 0, inv_texel_ = 0;
  std::vector<std::int32_t> dir_;  ///< per tile of the pane: its slot, or -1
  /// Tiles are kept in chunks of kChunkTiles that never move (a growing vector would copy the
  /// whole film, and fault in fresh pages, each time it grew).
  static constexpr int kChunkTiles = 1024;
  std::vector<std::vector<Units>> chunks_;
  std::vector<std::uint32_t> tile_key_;  ///< per slot: its tile index (free slots keep theirs)
  std::vector<std::int32_t> free_;       ///< slots to reuse
  struct Run {
    int j, i0, i1;
    double s0, ds;  ///< the first texel's offset across the band over its half-width, and its step
    int back0, back1;  ///< texels back0..back1 of the row lie before the segment's start
  };
  /// The rows of the band begun a texel before (x0, y0) into runs_; returns their texel count.
  std::size_t band_runs(double x0, double y0, double x1, double y1, double half_width_m);
  std::vector<Run> runs_;          ///< the rows of the band being written
  std::uint64_t total_units_ = 0;  ///< sum of every texel
};

}  // namespace rivulet::sim
