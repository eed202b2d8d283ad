#pragma once
// The colour of each 3D point: the mean of the image colours at its observations (bilinear at
// the 2D points), each registered image read once. The colour-corrected copies are what a
// project's later stages see, so those are read where they exist.
#include <map>
#include <string>

#include "benthic/core/progress.h"
#include "benthic/model/reconstruction.h"

namespace benthic {

// `paths`: the file of each registered image. Returns the number of images that could not be
// read (logged as warnings naming them); their observations are left out, and a point seen by
// none keeps its grey.
int ColourPoints(Reconstruction& model, const std::map<ImageId, std::string>& paths,
                 ProgressSink& progress = NoProgress());

}  // namespace benthic
