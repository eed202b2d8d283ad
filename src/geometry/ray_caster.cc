// The Embree translation unit of RayCaster (ray_caster.h): the mesh in an Embree scene, single
// rays and packets of up to 16, hits refined in double precision on their triangle.
#include "benthic/geometry/ray_caster.h"

#include <Eigen/Geometry>
#include <embree3/rtcore.h>

#include <cmath>
#include <limits>

#include "benthic/core/error.h"

namespace benthic {

struct RayCaster::Scene {
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  ~Scene() {
    if (scene) rtcReleaseScene(scene);
    if (device) rtcReleaseDevice(device);
  }
};

RayCaster::RayCaster(const TriangleMesh& mesh) : mesh_(mesh), scene_(std::make_unique<Scene>()) {
  // No "threads=N": Embree runs on oneTBB and would cap the whole process at N threads.
  scene_->device = rtcNewDevice(nullptr);
  Ensure(scene_->device != nullptr, "Embree: cannot create a device");
  RTCDevice device = scene_->device;
  RTCScene scene = scene_->scene = rtcNewScene(device);
  // Watertight: a ray through a shared edge or vertex hits one of the triangles.
  rtcSetSceneFlags(scene, RTC_SCENE_FLAG_ROBUST);
  RTCGeometry geometry = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
  auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(
      geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float),
      mesh.vertices.size()));
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    for (int k = 0; k < 3; ++k) vertices[3 * i + k] = static_cast<float>(mesh.vertices[i][k]);
  }
  auto* indices = static_cast<unsigned*>(rtcSetNewGeometryBuffer(
      geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned),
      mesh.faces.size()));
  for (std::size_t i = 0; i < mesh.faces.size(); ++i) {
    for (int k = 0; k < 3; ++k) indices[3 * i + k] = static_cast<unsigned>(mesh.faces[i][k]);
  }
  rtcCommitGeometry(geometry);
  rtcAttachGeometry(scene, geometry);
  rtcReleaseGeometry(geometry);
  rtcSetSceneBuildQuality(scene, RTC_BUILD_QUALITY_HIGH);
  rtcCommitScene(scene);
}

RayCaster::~RayCaster() = default;

std::optional<RayHit> RayCaster::Cast(const Eigen::Vector3d& origin,
                                      const Eigen::Vector3d& d) const {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRayHit rh{};
  rh.ray.org_x = static_cast<float>(origin.x());
  rh.ray.org_y = static_cast<float>(origin.y());
  rh.ray.org_z = static_cast<float>(origin.z());
  rh.ray.dir_x = static_cast<float>(d.x());
  rh.ray.dir_y = static_cast<float>(d.y());
  rh.ray.dir_z = static_cast<float>(d.z());
  rh.ray.tnear = 0.0f;
  rh.ray.tfar = std::numeric_limits<float>::infinity();
  rh.ray.mask = 0xffffffffu;
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(scene_->scene, &context, &rh);
  if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return std::nullopt;
  return Refine(origin, d, rh.hit.primID, rh.ray.tfar);
}

void RayCaster::CastPacket(const Eigen::Vector3d* origins, const Eigen::Vector3d* d, int count,
                           std::optional<RayHit>* hits, bool exact) const {
  Ensure(count >= 0 && count <= kPacket, "RayCaster::CastPacket: at most 16 rays");
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;  // e.g. neighbouring pixels' rays
  alignas(64) RTCRayHit16 rh{};
  alignas(64) int valid[kPacket] = {};
  for (int i = 0; i < count; ++i) {
    valid[i] = -1;
    rh.ray.org_x[i] = static_cast<float>(origins[i].x());
    rh.ray.org_y[i] = static_cast<float>(origins[i].y());
    rh.ray.org_z[i] = static_cast<float>(origins[i].z());
    rh.ray.dir_x[i] = static_cast<float>(d[i].x());
    rh.ray.dir_y[i] = static_cast<float>(d[i].y());
    rh.ray.dir_z[i] = static_cast<float>(d[i].z());
    rh.ray.tnear[i] = 0.0f;
    rh.ray.tfar[i] = std::numeric_limits<float>::infinity();
    rh.ray.mask[i] = 0xffffffffu;
    rh.hit.geomID[i] = RTC_INVALID_GEOMETRY_ID;
  }
  rtcIntersect16(valid, scene_->scene, &context, &rh);
  for (int i = 0; i < count; ++i) {
    if (rh.hit.geomID[i] == RTC_INVALID_GEOMETRY_ID) {
      hits[i].reset();
    } else if (exact) {
      hits[i] = Refine(origins[i], d[i], rh.hit.primID[i], rh.ray.tfar[i]);
    } else {
      RayHit& hit = hits[i].emplace();
      hit.distance = rh.ray.tfar[i];
      hit.point = origins[i] + hit.distance * d[i];
      hit.triangle = rh.hit.primID[i];
    }
  }
}

bool RayCaster::Occluded(const Eigen::Vector3d& origin, const Eigen::Vector3d& d,
                         double distance) const {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRay ray{};
  ray.org_x = static_cast<float>(origin.x());
  ray.org_y = static_cast<float>(origin.y());
  ray.org_z = static_cast<float>(origin.z());
  ray.dir_x = static_cast<float>(d.x());
  ray.dir_y = static_cast<float>(d.y());
  ray.dir_z = static_cast<float>(d.z());
  ray.tnear = 0.0f;
  ray.tfar = static_cast<float>(distance);
  ray.mask = 0xffffffffu;
  rtcOccluded1(scene_->scene, &context, &ray);
  return ray.tfar < 0;  // Embree sets tfar to -inf when something blocks the ray
}

void RayCaster::OccludedPacket(const Eigen::Vector3d* origins, const Eigen::Vector3d* d,
                               const double* distances, int count, bool* occluded) const {
  Ensure(count >= 0 && count <= kPacket, "RayCaster::OccludedPacket: at most 16 rays");
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
  alignas(64) RTCRay16 ray{};
  alignas(64) int valid[kPacket] = {};
  for (int i = 0; i < count; ++i) {
    valid[i] = -1;
    ray.org_x[i] = static_cast<float>(origins[i].x());
    ray.org_y[i] = static_cast<float>(origins[i].y());
    ray.org_z[i] = static_cast<float>(origins[i].z());
    ray.dir_x[i] = static_cast<float>(d[i].x());
    ray.dir_y[i] = static_cast<float>(d[i].y());
    ray.dir_z[i] = static_cast<float>(d[i].z());
    ray.tnear[i] = 0.0f;
    ray.tfar[i] = static_cast<float>(distances[i]);
    ray.mask[i] = 0xffffffffu;
  }
  rtcOccluded16(valid, scene_->scene, &context, &ray);
  for (int i = 0; i < count; ++i) occluded[i] = ray.tfar[i] < 0;  // -inf: something blocks it
}

RayHit RayCaster::Refine(const Eigen::Vector3d& origin, const Eigen::Vector3d& d,
                         unsigned triangle, double embree_distance) const {
  // Intersect the ray with the hit triangle's plane exactly, in double precision.
  const Eigen::Vector3i tri = mesh_.faces[triangle];
  const Eigen::Vector3d& a = mesh_.vertices[tri[0]];
  const Eigen::Vector3d& b = mesh_.vertices[tri[1]];
  const Eigen::Vector3d& c = mesh_.vertices[tri[2]];
  const Eigen::Vector3d n = (b - a).cross(c - a);
  const double denom = n.dot(d);
  RayHit hit;
  hit.distance = std::abs(denom) > 1e-15 ? n.dot(a - origin) / denom : embree_distance;
  hit.point = origin + hit.distance * d;
  hit.triangle = triangle;
  return hit;
}

}  // namespace benthic
