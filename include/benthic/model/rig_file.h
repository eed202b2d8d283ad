#pragma once
// benthic's rig file, rig.txt: the stereo part of a sparse model, beside COLMAP's cameras.txt,
// images.txt and points3D.txt (which COLMAP reads without it). A text file:
//
//   benthic-rig 1
//   # RIG RIG_ID LEFT_CAMERA_ID RIGHT_CAMERA_ID QW QX QY QZ TX TY TZ   (right_from_left)
//   # FRAME FRAME_ID RIG_ID LEFT_IMAGE_ID RIGHT_IMAGE_ID QW QX QY QZ TX TY TZ   (rig_from_world)
//   RIG 1 1 2 0.99999 0.001 ...
//   FRAME 4 1 7 8 0.7071 ...
//
// The first line is the magic "benthic-rig" and the format version (1); '#' lines are
// comments. Ids are the model's (cameras.txt, images.txt). Numbers carry 17 significant digits.
// The rig frame is the left camera, so the left image's cam_from_world equals the frame's
// rig_from_world and the right image's is right_from_left * rig_from_world.
#include <string>

#include "benthic/model/reconstruction.h"

namespace benthic {

inline constexpr int kRigFileVersion = 1;

// Writes model.rigs and model.frames to `path` atomically.
void WriteRigFile(const std::string& path, const Reconstruction& model);

// Fills model.rigs and model.frames from `path`; model.images must already hold the images.
// BadInput naming the file and line for: another magic, a newer version, a malformed line, a
// repeated id, a frame whose rig is not in the file or whose images are not in the model (or
// use other cameras than the rig's), and a frame whose image poses differ from rig_from_world
// and right_from_left * rig_from_world by more than 1e-6 (radians; metres, relative beyond 1 m).
void ReadRigFile(const std::string& path, Reconstruction& model);

// Writes <model_dir>/rig.txt for a stereo model; for a mono model, removes a rig.txt left
// there by an earlier stereo model (it would be read back with the new model).
void WriteOrRemoveRigFile(const std::string& model_dir, const Reconstruction& model);

}  // namespace benthic
