/// @file droplet_mesh.h
/// @brief The drops as a triangle mesh for ray tracing (DESIGN.md "Compositing" step 5,
/// raytrace): the zero crossing of the `droplets` level set meshed with OpenVDB's volumeToMesh,
/// with smooth normals from the level set's gradient, in an Embree 3 scene. Faces lying on the
/// glass face (the caps' bases, where water meets glass) are left out: the glass is handled as
/// an exact plane by the tracer.
#pragma once

#include <cstddef>
#include <limits>
#include <memory>
#include <optional>
#include <vector>

#include <openvdb/openvdb.h>

#include "rivulet/comp/optics/optics.h"

namespace rivulet::comp {

struct MeshHit {
  double distance = 0;   ///< along the ray
  Vec3 normal{0, 0, 1};  ///< unit outward normal (water to air), interpolated
};

class DropletMesh {
 public:
  /// Meshes `grid` (a level set, world metres) and builds the Embree scene. `glass_face_z` is
  /// the face the drops sit on (0 near side, -thickness far side). `adaptivity` (0-1) lets
  /// volumeToMesh merge flat regions into larger polygons (fewer primitives, but its merging
  /// passes cost more than Embree saves: 0 measured faster end to end, docs/benchmarks.md).
  DropletMesh(const openvdb::FloatGrid& grid, double glass_face_z, double adaptivity = 0.0);
  ~DropletMesh();
  DropletMesh(const DropletMesh&) = delete;
  DropletMesh& operator=(const DropletMesh&) = delete;

  /// The nearest surface along `dir` from `origin` between t_near and t_far. Thread-safe.
  std::optional<MeshHit> intersect(const Vec3& origin, const Vec3& dir, double t_near,
                                   double t_far) const;
  /// Triangles of the mesh (a quad counts as two, a triangle as one).
  std::size_t triangle_count() const { return triangle_count_; }
  /// The lowest and highest z of the mesh (+inf and -inf when empty): rays leaving that slab
  /// meet no more water.
  double lowest_z() const { return lowest_z_; }
  double highest_z() const { return highest_z_; }

 private:
  /// The Embree device and scene over vertices_ and quads_.
  void build_scene(std::size_t vertex_count);

  std::vector<float> vertices_;  ///< x, y, z per vertex (and one float of padding for Embree)
  std::vector<float> normals_;   ///< x, y, z per vertex
  std::vector<unsigned> quads_;  ///< four vertex indices per quad (a triangle repeats its last)
  std::size_t triangle_count_ = 0;
  double lowest_z_ = std::numeric_limits<double>::infinity();
  double highest_z_ = -std::numeric_limits<double>::infinity();
  struct Embree;
  std::unique_ptr<Embree> embree_;
};

}  // namespace rivulet::comp
