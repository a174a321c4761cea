// Level set -> mesh (OpenVDB volumeToMesh) -> Embree 3 scene. See droplet_mesh.h.
#include "rivulet/comp/optics/droplet_mesh.h"

#include <cmath>
#include <limits>
#include <tuple>
#include <utility>

#include <embree3/rtcore.h>
#include <fmt/format.h>
#include <oneapi/tbb/blocked_range.h>
#include <oneapi/tbb/parallel_for.h>
#include <oneapi/tbb/parallel_reduce.h>
#include <openvdb/tools/VolumeToMesh.h>

#include "rivulet/core/error.h"

namespace rivulet::comp {

struct DropletMesh::Embree {
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  ~Embree() {
    if (scene) rtcReleaseScene(scene);
    if (device) rtcReleaseDevice(device);
  }
};

namespace {

// Meshes the zero crossing of `grid`. The caps' bases lie on the glass and are not wanted (the
// tracer has the exact plane): the one row of voxel cells that straddles the glass face is
// masked out, so they are never meshed.
void mesh_level_set(openvdb::tools::VolumeToMesh& mesher, const openvdb::FloatGrid& grid,
                    double glass_face_z) {
  const openvdb::CoordBBox active = grid.evalActiveVoxelBoundingBox();
  if (!active.empty()) {
    const int base_row = static_cast<int>(
        std::floor(grid.transform().worldToIndex(openvdb::Vec3d(0, 0, glass_face_z)).z()));
    auto base = openvdb::BoolGrid::create(false);
    base->setTransform(grid.transform().copy());
    base->fill(
        openvdb::CoordBBox(openvdb::Coord(active.min().x() - 1, active.min().y() - 1, base_row),
                           openvdb::Coord(active.max().x() + 1, active.max().y() + 1, base_row)),
        true, true);
    mesher.setSurfaceMask(base, true);
  }
  mesher(grid);
}

// The unit gradient of the level set's trilinear interpolant in the voxel cell holding world
// point `p` (volumeToMesh puts one point inside each cell it meshes): eight values.
template <typename AccessorT>
openvdb::Vec3d smooth_normal(AccessorT& acc, const openvdb::math::Transform& xform,
                             const openvdb::Vec3d& p) {
  const openvdb::Vec3d q = xform.worldToIndex(p);
  const openvdb::Coord c0(static_cast<int>(std::floor(q.x())), static_cast<int>(std::floor(q.y())),
                          static_cast<int>(std::floor(q.z())));
  const openvdb::Vec3d f = q - c0.asVec3d();
  double v[2][2][2];
  for (int a = 0; a < 2; ++a)
    for (int b = 0; b < 2; ++b)
      for (int c = 0; c < 2; ++c) v[a][b][c] = acc.getValue(c0.offsetBy(a, b, c));
  const double fx = f.x(), fy = f.y(), fz = f.z();
  openvdb::Vec3d g(0.0);
  for (int b = 0; b < 2; ++b)
    for (int c = 0; c < 2; ++c)
      g.x() += (v[1][b][c] - v[0][b][c]) * (b ? fy : 1 - fy) * (c ? fz : 1 - fz);
  for (int a = 0; a < 2; ++a)
    for (int c = 0; c < 2; ++c)
      g.y() += (v[a][1][c] - v[a][0][c]) * (a ? fx : 1 - fx) * (c ? fz : 1 - fz);
  for (int a = 0; a < 2; ++a)
    for (int b = 0; b < 2; ++b)
      g.z() += (v[a][b][1] - v[a][b][0]) * (a ? fx : 1 - fx) * (b ? fy : 1 - fy);
  const double len = g.length();
  if (len > 0) g /= len;
  return g;
}

// The mesher's points as Embree's vertex buffer (x, y, z and one float of padding at the end:
// Embree reads a shared float3 buffer with 16-byte loads) and their smooth normals.
void copy_vertices(const openvdb::FloatGrid& grid, const openvdb::Vec3s* points, std::size_t nv,
                   std::vector<float>& vertices, std::vector<float>& normals) {
  vertices.resize(nv * 3 + 1);
  normals.resize(nv * 3);
  const openvdb::math::Transform& xform = grid.transform();
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, nv, 4096),
                    [&](const tbb::blocked_range<std::size_t>& range) {
                      auto acc = grid.getConstAccessor();
                      for (std::size_t i = range.begin(); i < range.end(); ++i) {
                        const openvdb::Vec3d p = points[i];
                        const openvdb::Vec3d g = smooth_normal(acc, xform, p);
                        for (int a = 0; a < 3; ++a) {
                          vertices[i * 3 + a] = static_cast<float>(p[a]);
                          normals[i * 3 + a] = static_cast<float>(g[a]);
                        }
                      }
                    });
}

// The polygons off the glass face as Embree quads: the quads as they are and each triangle as a
// quad with its last vertex repeated (half the primitives of splitting the quads: a faster
// build and traversal). The pools (one per leaf range) are counted, then filled, in parallel,
// each at its offset. Returns the number of triangles.
std::size_t gather_quads(const openvdb::tools::VolumeToMesh& mesher, const openvdb::Vec3s* points,
                         double glass_face_z, double voxel, std::vector<unsigned>& quads) {
  const double on_glass = 0.5 * voxel;
  auto on_face = [&](unsigned v) { return std::abs(points[v].z() - glass_face_z) <= on_glass; };
  const std::size_t pools = mesher.polygonPoolListSize();
  const openvdb::tools::PolygonPool* pool_list = mesher.polygonPoolList().get();
  auto visit = [&](const openvdb::tools::PolygonPool& pool, auto&& take) {
    for (std::size_t i = 0; i < pool.numTriangles(); ++i) {
      const openvdb::Vec3I& t = pool.triangle(i);
      if (!(on_face(t[0]) && on_face(t[1]) && on_face(t[2]))) take(t[0], t[1], t[2], t[2]);
    }
    for (std::size_t i = 0; i < pool.numQuads(); ++i) {
      const openvdb::Vec4I& q = pool.quad(i);
      if (!(on_face(q[0]) && on_face(q[1]) && on_face(q[2]) && on_face(q[3]))) {
        take(q[0], q[1], q[2], q[3]);
      }
    }
  };
  std::vector<std::size_t> offset(pools + 1, 0), triangles(pools, 0);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, pools), [&](const auto& range) {
    for (std::size_t n = range.begin(); n < range.end(); ++n) {
      visit(pool_list[n], [&](unsigned, unsigned, unsigned c, unsigned d) {
        ++offset[n + 1];
        triangles[n] += c == d ? 1 : 2;
      });
    }
  });
  std::size_t triangle_count = 0;
  for (std::size_t n = 0; n < pools; ++n) {
    offset[n + 1] += offset[n];
    triangle_count += triangles[n];
  }
  quads.resize(offset[pools] * 4);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, pools), [&](const auto& range) {
    for (std::size_t n = range.begin(); n < range.end(); ++n) {
      unsigned* out = quads.data() + offset[n] * 4;
      visit(pool_list[n], [&](unsigned a, unsigned b, unsigned c, unsigned d) {
        *out++ = a;
        *out++ = b;
        *out++ = c;
        *out++ = d;
      });
    }
  });
  return triangle_count;
}

// The lowest and highest z of the points (+inf, -inf for none).
std::pair<double, double> z_range(const openvdb::Vec3s* points, std::size_t nv) {
  using Range = std::pair<double, double>;
  return tbb::parallel_reduce(
      tbb::blocked_range<std::size_t>(0, nv, 1 << 16),
      Range{std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()},
      [&](const tbb::blocked_range<std::size_t>& range, Range r) {
        for (std::size_t i = range.begin(); i < range.end(); ++i) {
          r.first = std::min(r.first, double(points[i].z()));
          r.second = std::max(r.second, double(points[i].z()));
        }
        return r;
      },
      [](const Range& a, const Range& b) {
        return Range{std::min(a.first, b.first), std::max(a.second, b.second)};
      });
}

}  // namespace

DropletMesh::DropletMesh(const openvdb::FloatGrid& grid, double glass_face_z, double adaptivity)
    : embree_(std::make_unique<Embree>()) {
  openvdb::tools::VolumeToMesh mesher(0.0, adaptivity, true);
  mesh_level_set(mesher, grid, glass_face_z);
  // Read straight from the mesher's lists (the mesh of a 10k-drop frame is ~100 MB: no copies).
  const openvdb::Vec3s* points = mesher.pointList().get();
  const std::size_t nv = mesher.pointListSize();
  copy_vertices(grid, points, nv, vertices_, normals_);
  triangle_count_ = gather_quads(mesher, points, glass_face_z, grid.voxelSize()[0], quads_);
  std::tie(lowest_z_, highest_z_) = z_range(points, nv);
  mesher.pointList().reset();  // freed before Embree builds
  mesher.polygonPoolList().reset();
  build_scene(nv);
}

void DropletMesh::build_scene(std::size_t vertex_count) {
  embree_->device = rtcNewDevice("threads=0,hugepages=1");
  if (!embree_->device) throw Error("Embree: could not create a device");
  embree_->scene = rtcNewScene(embree_->device);
  rtcSetSceneBuildQuality(embree_->scene, RTC_BUILD_QUALITY_LOW);
  if (!quads_.empty()) {
    RTCGeometry geom = rtcNewGeometry(embree_->device, RTC_GEOMETRY_TYPE_QUAD);
    rtcSetSharedGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, vertices_.data(),
                               0, 3 * sizeof(float), vertex_count);
    rtcSetSharedGeometryBuffer(geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT4, quads_.data(), 0,
                               4 * sizeof(unsigned), quads_.size() / 4);
    rtcCommitGeometry(geom);
    rtcAttachGeometry(embree_->scene, geom);
    rtcReleaseGeometry(geom);
  }
  rtcCommitScene(embree_->scene);
  if (rtcGetDeviceError(embree_->device) != RTC_ERROR_NONE) {
    throw Error(fmt::format("Embree: building the scene of {} triangles failed", triangle_count()));
  }
}

DropletMesh::~DropletMesh() = default;

std::optional<MeshHit> DropletMesh::intersect(const Vec3& origin, const Vec3& dir, double t_near,
                                              double t_far) const {
  if (quads_.empty()) return std::nullopt;
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRayHit rh;
  rh.ray.org_x = static_cast<float>(origin.x);
  rh.ray.org_y = static_cast<float>(origin.y);
  rh.ray.org_z = static_cast<float>(origin.z);
  rh.ray.dir_x = static_cast<float>(dir.x);
  rh.ray.dir_y = static_cast<float>(dir.y);
  rh.ray.dir_z = static_cast<float>(dir.z);
  rh.ray.tnear = static_cast<float>(t_near);
  rh.ray.tfar = t_far < std::numeric_limits<float>::max() ? static_cast<float>(t_far)
                                                          : std::numeric_limits<float>::infinity();
  rh.ray.mask = 0xFFFFFFFFu;
  rh.ray.time = 0;
  rh.ray.flags = 0;
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(embree_->scene, &context, &rh);
  if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return std::nullopt;
  // Embree's quad (v0 v1 v2 v3) is the triangles (v0 v1 v3) and (v2 v3 v1), with u, v over the
  // quad: barycentric in the first, 1 - u and 1 - v in the second.
  const unsigned* quad = quads_.data() + static_cast<std::size_t>(rh.hit.primID) * 4;
  const float u = rh.hit.u, v = rh.hit.v;
  const bool first = u + v <= 1.0f;
  const unsigned corner[3] = {first ? quad[0] : quad[2], quad[1], quad[3]};
  const float weight[3] = {first ? 1.0f - u - v : u + v - 1.0f, first ? u : 1.0f - v,
                           first ? v : 1.0f - u};
  Vec3 n(0, 0, 0);
  for (int c = 0; c < 3; ++c) {
    for (int a = 0; a < 3; ++a) n[a] += weight[c] * normals_[corner[c] * 3 + a];
  }
  if (!(n.length2() > 0)) n = Vec3(rh.hit.Ng_x, rh.hit.Ng_y, rh.hit.Ng_z);
  MeshHit hit;
  hit.distance = rh.ray.tfar;
  hit.normal = n.normalized();
  return hit;
}

}  // namespace rivulet::comp
