// The droplets level set from the water height field (see vdb_level_set.h for the geometry).
#include "rivulet/io/vdb_level_set.h"

#include <openvdb/tools/Prune.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include <fmt/format.h>
#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include "rivulet/core/error.h"

namespace rivulet::io {

namespace {

constexpr int kTileColumns = 8;  // = openvdb::FloatTree::LeafNodeType::DIM: tiles own whole leaves

int floor_div(long long v, int d) {
  return static_cast<int>(v >= 0 ? v / d : -((-v + d - 1) / d));
}

struct TileKey {
  int ti, tj;
  bool operator<(const TileKey& o) const { return ti != o.ti ? ti < o.ti : tj < o.tj; }
  bool operator==(const TileKey& o) const { return ti == o.ti && tj == o.tj; }
};

/// The 8x8-column tiles that any drop's reach (plus the band) touches, sorted, unique.
std::vector<TileKey> touched_tiles(const field::HeightField& field, double voxel_m, double band_m) {
  std::vector<TileKey> tiles;
  for (const field::CapShape& c : field.caps()) {
    if (!(c.reach_m > 0)) continue;
    const double r = c.reach_m + band_m;
    const int t0 = floor_div(std::llround(std::floor((c.x_m - r) / voxel_m)), kTileColumns);
    const int t1 = floor_div(std::llround(std::ceil((c.x_m + r) / voxel_m)), kTileColumns);
    const int u0 = floor_div(std::llround(std::floor((c.y_m - r) / voxel_m)), kTileColumns);
    const int u1 = floor_div(std::llround(std::ceil((c.y_m + r) / voxel_m)), kTileColumns);
    for (int tj = u0; tj <= u1; ++tj)
      for (int ti = t0; ti <= t1; ++ti) tiles.push_back({ti, tj});
  }
  std::sort(tiles.begin(), tiles.end());
  tiles.erase(std::unique(tiles.begin(), tiles.end()), tiles.end());
  return tiles;
}

/// One thread's share of the grids (tiles are disjoint, so the trees merge node by node).
struct Partial {
  openvdb::FloatGrid::Ptr level_set;
  openvdb::Vec3SGrid::Ptr velocity;
};

/// Voxel row n has its centre at z' = (n + 1/2) voxel; the lowest row in the band is n_low (-3
/// for the default band). Rows are indexed so that rows n_low to n_low + 7 fill one leaf (index
/// z = n - n_low near, n_low - 1 - n far: z grows away from the glass near and towards it far),
/// which keeps a small drop's band in one or two leaves of 8 rows.
int lowest_row(const LevelSetOptions& o) {
  return static_cast<int>(std::floor(-o.half_width_voxels - 0.5)) + 1;
}

/// The caps field over one tile's 8x8 columns, as the band needs it.
struct TileColumns {
  double f[kTileColumns * kTileColumns];     ///< caps field (m)
  double norm[kTileColumns * kTileColumns];  ///< |(1, grad f)|
  int drop[kTileColumns * kTileColumns];     ///< dominant drop, -1: column outside the band
  int n_top = 0;                             ///< highest voxel row any column needs
};

/// Fills the leaves of one 8x8-column tile directly (one leaf per 8 voxel rows), so each voxel
/// costs one distance and one store, not a tree descent.
class TileWriter {
 public:
  TileWriter(const field::HeightField& field, const LevelSetOptions& o)
      : field_(field),
        voxel_(o.voxel_m),
        band_(o.half_width_voxels * o.voxel_m),
        sign_(o.face == sim::DropsSide::Near ? 1 : -1),
        n_low_(lowest_row(o)),
        velocity_(o.velocity) {}

  void write_tile(const TileKey& t, Partial& out) const {
    TileColumns c;
    if (!sample_tile(t, c)) return;
    auto ls = out.level_set->getAccessor();
    auto vel = out.velocity->getAccessor();
    const float background = static_cast<float>(band_);
    for (int n0 = n_low_; n0 <= c.n_top; n0 += kTileColumns) {  // one leaf per 8 rows
      const openvdb::Coord origin(t.ti * kTileColumns, t.tj * kTileColumns,
                                  floor_div(index_z(n0), kTileColumns) * kTileColumns);
      auto* leaf = ls.touchLeaf(origin);
      openvdb::Vec3STree::LeafNodeType* vleaf = velocity_ ? vel.touchLeaf(origin) : nullptr;
      for (int k = 0; k < kTileColumns * kTileColumns; ++k) {
        if (c.drop[k] < 0) continue;
        const int di = k % kTileColumns, dj = k / kTileColumns;
        const int n1 = std::min(n0 + kTileColumns - 1, top_row(c.f[k]));
        const sim::Droplet& drop = field_.drops()[static_cast<std::size_t>(c.drop[k])];
        const openvdb::Vec3s v(static_cast<float>(drop.vx_m_s), static_cast<float>(drop.vy_m_s),
                               0.f);
        for (int n = n0; n <= n1; ++n) {
          const double zp = (n + 0.5) * voxel_;
          const double d = std::max((zp - c.f[k]) / c.norm[k], -zp);
          if (d >= band_) continue;
          const openvdb::Index offset =
              leaf->coordToOffset(openvdb::Coord(origin.x() + di, origin.y() + dj, index_z(n)));
          if (d <= -band_) {
            leaf->setValueOff(offset, -background);
          } else {
            leaf->setValueOn(offset, static_cast<float>(d));
            if (vleaf) vleaf->setValueOn(offset, v);
          }
        }
      }
    }
  }

 private:
  /// Index z of voxel row n (see lowest_row).
  int index_z(int n) const { return sign_ > 0 ? n - n_low_ : n_low_ - 1 - n; }

  /// Highest voxel row the band of a column with field f needs.
  int top_row(double f) const {
    return static_cast<int>(std::ceil((std::max(f, 0.0) + band_) / voxel_ - 0.5));
  }

  /// Fills `c` for tile `t`; false when no column of it reaches the band.
  bool sample_tile(const TileKey& t, TileColumns& c) const {
    bool any = false;
    c.n_top = n_low_;
    for (int k = 0; k < kTileColumns * kTileColumns; ++k) {
      const int i = t.ti * kTileColumns + k % kTileColumns;
      const int j = t.tj * kTileColumns + k / kTileColumns;
      field::WaterSample s;
      field_.sample_caps(i * voxel_, j * voxel_, s);
      c.drop[k] = -1;
      if (s.drop < 0 || !std::isfinite(s.cap_field_m)) continue;
      const double norm = std::sqrt(1.0 + s.cap_dx * s.cap_dx + s.cap_dy * s.cap_dy);
      if (-s.cap_field_m / norm >= band_) continue;  // the whole column is outside the band
      c.f[k] = s.cap_field_m;
      c.norm[k] = norm;
      c.drop[k] = s.drop;
      c.n_top = std::max(c.n_top, top_row(s.cap_field_m));
      any = true;
    }
    return any;
  }

  const field::HeightField& field_;
  double voxel_, band_;
  int sign_;
  int n_low_;
  bool velocity_;
};

}  // namespace

openvdb::math::Transform::Ptr droplet_transform(const LevelSetOptions& o) {
  if (!(o.voxel_m > 0) || !std::isfinite(o.voxel_m)) {
    throw ValueError(fmt::format("voxel size {} m: expected a positive size", o.voxel_m));
  }
  auto transform = openvdb::math::Transform::createLinearTransform(o.voxel_m);
  const int n_low = lowest_row(o);
  const double offset = o.face == sim::DropsSide::Near
                            ? (n_low + 0.5) * o.voxel_m
                            : -o.glass_thickness_m - (n_low - 0.5) * o.voxel_m;
  transform->postTranslate(openvdb::Vec3d(0, 0, offset));
  return transform;
}

DropletGrids build_droplet_grids(const field::HeightField& field, const LevelSetOptions& o) {
  openvdb::initialize();
  if (!(o.half_width_voxels >= 1) || !std::isfinite(o.half_width_voxels)) {
    throw ValueError(
        fmt::format("narrow band of {} voxels: expected at least 1", o.half_width_voxels));
  }
  const auto transform = droplet_transform(o);
  const double band_m = o.half_width_voxels * o.voxel_m;
  const float background = static_cast<float>(band_m);
  const std::vector<TileKey> tiles = touched_tiles(field, o.voxel_m, band_m);
  const TileWriter writer(field, o);

  tbb::enumerable_thread_specific<Partial> partials([&] {
    return Partial{openvdb::FloatGrid::create(background),
                   openvdb::Vec3SGrid::create(openvdb::Vec3s(0))};
  });
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, tiles.size(), 16),
                    [&](const tbb::blocked_range<std::size_t>& r) {
                      Partial& p = partials.local();
                      for (std::size_t k = r.begin(); k != r.end(); ++k)
                        writer.write_tile(tiles[k], p);
                    });

  DropletGrids out;
  out.droplets = openvdb::FloatGrid::create(background);
  if (o.velocity) out.velocity = openvdb::Vec3SGrid::create(openvdb::Vec3s(0));
  for (Partial& p : partials) {
    out.droplets->tree().merge(p.level_set->tree(), openvdb::MERGE_NODES);
    if (o.velocity) out.velocity->tree().merge(p.velocity->tree(), openvdb::MERGE_NODES);
  }
  openvdb::tools::pruneLevelSet(out.droplets->tree());
  out.droplets->setTransform(transform);
  out.droplets->setName("droplets");
  out.droplets->setGridClass(openvdb::GRID_LEVEL_SET);
  out.droplets->setSaveFloatAsHalf(true);
  if (o.velocity) {
    openvdb::tools::prune(out.velocity->tree());
    out.velocity->setTransform(transform->copy());
    out.velocity->setName("velocity");
    out.velocity->setVectorType(openvdb::VEC_CONTRAVARIANT_RELATIVE);
    out.velocity->setIsInWorldSpace(true);
  }
  return out;
}

}  // namespace rivulet::io
