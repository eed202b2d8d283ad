#pragma once
// Ray casting against a triangle mesh through Embree 3, shared by the stages that ask what a
// camera sees (benthic-synth's renderer, benthic-eval's --gt-visible, texturing next):
//
//   RayCaster(mesh)      an Embree scene of the mesh's triangles (single precision, robust
//                        flag: a ray through a shared edge or vertex hits one of the triangles,
//                        high build quality); the mesh is referenced, not copied, for the
//                        double-precision refinement below, so it must outlive the caster
//   Cast                 the closest hit along a ray, refined in double precision: the ray is
//                        intersected exactly with the plane of the triangle Embree hit
//   CastPacket           the same for up to 16 rays at once (Embree's packet traversal, marked
//                        coherent), refined on request, else with Embree's distance
//   Occluded(Packet)     whether any triangle lies along a ray closer than a distance
//
// Both sides of a triangle are hit. Directions are unit vectors, so distances are metres along
// the ray. The Embree device is created without a thread count: Embree runs on oneTBB, and a
// "threads=N" setting would cap the whole process at N threads. Queries are thread-safe.
#include <Eigen/Core>
#include <memory>
#include <optional>

#include "benthic/geometry/triangle_mesh.h"

namespace benthic {

struct RayHit {
  double distance = 0;  // along the unit ray direction, metres
  Eigen::Vector3d point{0, 0, 0};
  unsigned int triangle = 0;  // index into the mesh's faces
};

class RayCaster {
 public:
  // The most rays CastPacket and OccludedPacket take at once (Embree's widest packet).
  static constexpr int kPacket = 16;

  // Throws InternalError when Embree cannot create its device.
  explicit RayCaster(const TriangleMesh& mesh);
  ~RayCaster();
  RayCaster(const RayCaster&) = delete;
  RayCaster& operator=(const RayCaster&) = delete;

  const TriangleMesh& Mesh() const { return mesh_; }

  // The first triangle along the ray, its distance and point refined in double precision.
  std::optional<RayHit> Cast(const Eigen::Vector3d& origin,
                             const Eigen::Vector3d& unit_direction) const;
  // Up to kPacket rays at once. `exact`: each hit refined like Cast() (the same values);
  // otherwise its distance is Embree's (single precision, about 1e-7 relative) and its point
  // origin + distance * direction.
  void CastPacket(const Eigen::Vector3d* origins, const Eigen::Vector3d* unit_directions,
                  int count, std::optional<RayHit>* hits, bool exact) const;
  // True when a triangle lies along the ray closer than `distance` (Embree's precision).
  bool Occluded(const Eigen::Vector3d& origin, const Eigen::Vector3d& unit_direction,
                double distance) const;
  // Occluded() for up to kPacket rays at once.
  void OccludedPacket(const Eigen::Vector3d* origins, const Eigen::Vector3d* unit_directions,
                      const double* distances, int count, bool* occluded) const;

 private:
  // The exact hit of a ray on triangle `triangle` (double precision).
  RayHit Refine(const Eigen::Vector3d& origin, const Eigen::Vector3d& d, unsigned triangle,
                double embree_distance) const;

  struct Scene;  // Embree's device and scene (only ray_caster.cc sees Embree's headers)
  const TriangleMesh& mesh_;
  std::unique_ptr<Scene> scene_;
};

}  // namespace benthic
