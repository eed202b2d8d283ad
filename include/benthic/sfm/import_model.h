#pragma once
// `benthic-sfm --import-colmap DIR`: a sparse model made by COLMAP (from the project's images,
// with any database) mapped onto the project, so that later stages can use it as benthic's own.
//
//  - Images are matched by name; the model's image ids become the project's (tracks and
//    point3d_ids follow). A model image whose name is not in the project is bad input.
//  - Cameras keep the model's parameters (its poses were estimated with them) and take the id
//    of their images' project camera; a model camera spanning several project cameras (or two
//    model cameras sharing one, or another image size) is bad input.
//  - A model image whose number of 2D points differs from the project's keypoints is imported
//    with a warning: its 2D points are not the project's keypoints.
//  - Stereo projects: each project frame whose two images are both in the model becomes a
//    ModelFrame with rig_from_world = the left image's cam_from_world, and its rig (right_from_left
//    from the calibration) goes into model.rigs. COLMAP estimated the right images' poses on
//    their own and in its own scale, so they are not right_from_left * rig_from_world until the
//    model is scaled and refined with the rig; the summary gives the scale.
#include <cstddef>
#include <string>

#include "benthic/core/database.h"
#include "benthic/model/reconstruction.h"

namespace benthic {

struct ImportSummary {
  std::size_t num_images = 0;               // model images, all in the project
  std::size_t num_keypoint_mismatches = 0;  // images whose 2D points are not the keypoints
  std::size_t num_frames = 0;               // stereo frames with both images in the model
  double mean_frame_baseline = 0;           // mean left-right centre distance, model units
  double mean_calibrated_baseline_m = 0;    // the same frames' calibrated baseline, metres
};

// Reads the COLMAP model in `dir` (colmap_model.h) and maps it onto the project `db`.
// BadInput naming `dir` or the database for what cannot be mapped (see above).
Reconstruction ImportColmapModel(const Database& db, const std::string& dir,
                                 ImportSummary* summary = nullptr);

// The mean distance between the left and right camera centres over model.frames, in model
// units (0 without frames). Against the rig's calibrated baseline it gives the model's scale.
double MeanFrameBaseline(const Reconstruction& model);

}  // namespace benthic
