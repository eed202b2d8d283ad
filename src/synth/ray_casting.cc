// The ray casting of Renderer (renderer.h): the mesh's ray caster (geometry/ray_caster.h, Embree)
// and the shading normal of a hit, interpolated from the mesh's vertex normals. The image
// formation is in renderer.cc.
#include "benthic/synth/renderer.h"

namespace benthic {

Renderer::Renderer(const TriangleMesh& mesh, const AlbedoMap& albedo)
    : caster_(mesh), albedo_(albedo) {}

std::optional<SurfaceHit> Renderer::Cast(const Eigen::Vector3d& origin,
                                         const Eigen::Vector3d& d) const {
  const std::optional<RayHit> hit = caster_.Cast(origin, d);
  if (!hit) return std::nullopt;
  return WithNormal(*hit);
}

SurfaceHit Renderer::WithNormal(const RayHit& hit) const {
  SurfaceHit out{hit};
  const TriangleMesh& mesh = caster_.Mesh();
  const Eigen::Vector3i tri = mesh.faces[hit.triangle];
  const Eigen::Vector3d& a = mesh.vertices[tri[0]];
  const Eigen::Vector3d& b = mesh.vertices[tri[1]];
  const Eigen::Vector3d& c = mesh.vertices[tri[2]];
  const Eigen::Vector3d n = (b - a).cross(c - a);
  // Barycentric weights of the point, for the interpolated normal.
  const Eigen::Vector3d& p = hit.point;
  const double area2 = n.squaredNorm();
  const double wa = (b - p).cross(c - p).dot(n) / area2;
  const double wb = (c - p).cross(a - p).dot(n) / area2;
  const double wc = 1.0 - wa - wb;
  out.normal = (wa * mesh.normals[tri[0]].cast<double>() +
                wb * mesh.normals[tri[1]].cast<double>() +
                wc * mesh.normals[tri[2]].cast<double>())
                   .normalized();
  return out;
}

}  // namespace benthic
