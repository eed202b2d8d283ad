// The statistics of a model: with --refine-rig the scale check must compare the frames' baseline
// with the calibrated one, not with the refined rig (which always agreed with itself).
#include "benthic/sfm/model_statistics.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

namespace benthic {
namespace {

// One frame whose right camera sits 0.12 m right of the left one; the rig says 0.12 m (as
// refined) and the project calibrated 0.10 m.
Reconstruction OneRefinedFrame() {
  Reconstruction model;
  ModelRig rig;
  rig.rig_id = RigId(1);
  rig.right_from_left.translation = Eigen::Vector3d(-0.12, 0, 0);
  model.rigs[rig.rig_id] = rig;
  for (const int id : {1, 2}) {
    ModelImage image;
    image.image_id = ImageId(id);
    image.cam_from_world.translation = Eigen::Vector3d(id == 1 ? 0 : -0.12, 0, 0);
    model.images[image.image_id] = image;
  }
  ModelFrame frame;
  frame.frame_id = FrameId(1);
  frame.rig_id = rig.rig_id;
  frame.left_image_id = ImageId(1);
  frame.right_image_id = ImageId(2);
  model.frames[frame.frame_id] = frame;
  return model;
}

TEST(ModelStatistics, TheCalibratedBaselineIsTheProjectsNotTheRefinedRigs) {
  const ModelStatistics s = ComputeStatistics(OneRefinedFrame(), {{RigId(1), 0.10}});
  EXPECT_NEAR(s.mean_baseline_m, 0.12, 1e-15);
  EXPECT_NEAR(s.rig_baseline_m, 0.12, 1e-15);
  EXPECT_NEAR(s.calibrated_baseline_m, 0.10, 1e-15);
  const nlohmann::json j = nlohmann::json::parse(StatisticsJson(s));
  EXPECT_NEAR(j["calibrated_baseline_m"].get<double>(), 0.10, 1e-15);
  EXPECT_NEAR(j["rig_baseline_m"].get<double>(), 0.12, 1e-15);
  // Without the project's figure, the model's rig stands for it.
  EXPECT_NEAR(ComputeStatistics(OneRefinedFrame()).calibrated_baseline_m, 0.12, 1e-15);
}

}  // namespace
}  // namespace benthic
