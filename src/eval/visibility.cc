// The ground truth the survey's cameras saw: projection into each image, then a shadow ray
// from the camera centre (visibility.h).
#include "benthic/eval/visibility.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <optional>

#include "benthic/camera/field_of_view.h"
#include "benthic/geometry/ray_caster.h"

namespace benthic {
namespace {

// One camera as the test needs it.
struct View {
  FieldOfView field;
  Eigen::Matrix3d rotation;   // cam_from_world's
  Eigen::Vector3d translation;
  Eigen::Vector3d centre;     // in the world
};

View ViewOf(const SurveyCamera& c) {
  return {FieldOfView(c.camera), c.cam_from_world.rotation.toRotationMatrix(),
          c.cam_from_world.translation, c.cam_from_world.Inverse().translation};
}

// Whether `p` projects inside the view's image, in front of it.
bool InImage(const View& view, const Eigen::Vector3d& p) {
  return view.field.Contains(view.rotation * p + view.translation);
}

bool Unblocked(const RayCaster& caster, const View& view, const Eigen::Vector3d& p,
               double tolerance) {
  const Eigen::Vector3d towards = p - view.centre;
  const double distance = towards.norm();
  if (!(distance > 0)) return false;
  return !caster.Occluded(view.centre, towards / distance, (1 - tolerance) * distance);
}

}  // namespace

std::vector<SurveyCamera> StereoSurveyCameras(const std::map<int, Rigid3d>& rig_from_world,
                                              const StereoRig& rig) {
  std::vector<SurveyCamera> cameras;
  for (const auto& [frame, pose] : rig_from_world) {
    cameras.push_back({rig.left, pose});
    cameras.push_back({rig.right, rig.right_from_left * pose});
  }
  return cameras;
}

std::vector<bool> SeenByCameras(const TriangleMesh& surface,
                                const std::vector<SurveyCamera>& cameras,
                                const std::vector<Eigen::Vector3d>& points,
                                const VisibilityOptions& options, const QueryProgress& progress) {
  std::vector<View> views;
  views.reserve(cameras.size());
  for (const SurveyCamera& c : cameras) views.push_back(ViewOf(c));
  const RayCaster caster(surface);
  std::optional<Progress> report;
  if (progress.sink) report.emplace(*progress.sink, progress.stage, progress.step, points.size());
  std::vector<unsigned char> seen(points.size(), 0);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, points.size(), 1024),
                    [&](const tbb::blocked_range<std::size_t>& range) {
                      for (std::size_t i = range.begin(); i != range.end(); ++i) {
                        int count = 0;
                        for (const View& view : views) {
                          if (count >= options.min_cameras) break;
                          count += InImage(view, points[i]) &&
                                   Unblocked(caster, view, points[i], options.occlusion_tolerance);
                        }
                        seen[i] = count >= options.min_cameras;
                      }
                      if (report) report->Advance(range.size());
                    });
  return {seen.begin(), seen.end()};
}

}  // namespace benthic
