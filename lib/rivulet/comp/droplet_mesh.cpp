// Level set -> mesh (OpenVDB volumeToMesh) -> Embree 3 scene. See droplet_mesh.h.
#include "rivulet/comp/droplet_mesh.h"

#include <cmath>
#include <limits>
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

DropletMesh::DropletMesh(const openvdb::FloatGrid& grid, double glass_face_z, double adaptivity)
    : embree_(std::make_unique<Embree>()) {
  // The caps' bases lie on the glass and are not wanted (the tracer has the exact plane): mask
  // out the one row of voxel cells that straddles the glass face, so they are never meshed.
  openvdb::tools::VolumeToMesh mesher(0.0, adaptivity, true);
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
  // Read straight from the mesher's lists (the mesh of a 10k-drop frame is ~100 MB: no copies).
  const openvdb::Vec3s* points = mesher.pointList().get();
  const double voxel = grid.voxelSize()[0];
  const std::size_t nv = mesher.pointListSize();
  vertices_.resize(nv * 3 + 1);  // Embree reads a shared float3 buffer with 16-byte loads
  normals_.resize(nv * 3);
  // Smooth normals: the gradient of the level set's trilinear interpolant in the voxel cell
  // holding each point (volumeToMesh puts one point inside each cell it meshes), eight values.
  const openvdb::math::Transform& xform = grid.transform();
  tbb::parallel_for(
      tbb::blocked_range<std::size_t>(0, nv, 4096),
      [&](const tbb::blocked_range<std::size_t>& range) {
        auto acc = grid.getConstAccessor();
        for (std::size_t i = range.begin(); i < range.end(); ++i) {
          const openvdb::Vec3d p = points[i];
          const openvdb::Vec3d q = xform.worldToIndex(p);
          const openvdb::Coord c0(static_cast<int>(std::floor(q.x())),
                                  static_cast<int>(std::floor(q.y())),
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
          for (int a = 0; a < 3; ++a) {
            vertices_[i * 3 + a] = static_cast<float>(p[a]);
            normals_[i * 3 + a] = static_cast<float>(g[a]);
          }
        }
      });
  const double on_glass = 0.5 * voxel;
  auto on_face = [&](unsigned v) { return std::abs(points[v].z() - glass_face_z) <= on_glass; };
  // Embree takes the quads as they are and each triangle as a quad with its last vertex
  // repeated (half the primitives of splitting the quads: a faster build and traversal). The
  // pools (one per leaf range) are counted, then filled, in parallel, each at its offset.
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
  for (std::size_t n = 0; n < pools; ++n) {
    offset[n + 1] += offset[n];
    triangle_count_ += triangles[n];
  }
  quads_.resize(offset[pools] * 4);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, pools), [&](const auto& range) {
    for (std::size_t n = range.begin(); n < range.end(); ++n) {
      unsigned* out = quads_.data() + offset[n] * 4;
      visit(pool_list[n], [&](unsigned a, unsigned b, unsigned c, unsigned d) {
        *out++ = a;
        *out++ = b;
        *out++ = c;
        *out++ = d;
      });
    }
  });
  using Range = std::pair<double, double>;
  const Range z_range = tbb::parallel_reduce(
      tbb::blocked_range<std::size_t>(0, nv, 1 << 16), Range{lowest_z_, highest_z_},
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
  lowest_z_ = z_range.first;
  highest_z_ = z_range.second;
  mesher.pointList().reset();  // freed before Embree builds
  mesher.polygonPoolList().reset();

  embree_->device = rtcNewDevice("threads=0,hugepages=1");
  if (!embree_->device) throw Error("Embree: could not create a device");
  embree_->scene = rtcNewScene(embree_->device);
  rtcSetSceneBuildQuality(embree_->scene, RTC_BUILD_QUALITY_LOW);
  if (!quads_.empty()) {
    RTCGeometry geom = rtcNewGeometry(embree_->device, RTC_GEOMETRY_TYPE_QUAD);
    rtcSetSharedGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, vertices_.data(),
                               0, 3 * sizeof(float), nv);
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
