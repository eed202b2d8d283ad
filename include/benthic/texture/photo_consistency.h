#pragma once
// The photo-consistency test (step 3 of texture.h): a view whose colour for a face is an outlier
// against the face's other views saw something else in front of it (a fish, a particle, a
// diver's fin) that the mesh does not hold, and is dropped from the face's candidates.
//
// Each view's colour (linear RGB, FaceObservation::colour) is written as its log brightness
// (log of the channels' mean) and its two log chromaticities (log r/g, log b/g). For a face
// with at least 3 views, a view is an outlier when, in any of the three, it lies further from
// the views' median than max(tolerance, 3 x 1.4826 x MAD) (the median absolute deviation: a
// robust spread), the tolerances being log 2.5 for brightness (the lights and the water change
// it between views) and 0.35 for chromaticity (the water shifts it with range), times
// `tolerance_factor`. At most half the face's views are dropped (the furthest first), so a
// face seen mostly through a cloud keeps its best half.
#include <cstddef>

#include "benthic/texture/observations.h"

namespace benthic {

struct ConsistencyOptions {
  double tolerance_factor = 1;
  int min_views = 3;  // faces with fewer views are not tested
};

// Removes the outlying views from each face's list; returns how many were removed.
std::size_t RejectInconsistentViews(FaceObservations& observations,
                                    const ConsistencyOptions& options = {});

// The indices of the outliers among one face's view colours (what the above does per face).
std::vector<int> InconsistentViews(const std::vector<Eigen::Vector3f>& colours,
                                   const ConsistencyOptions& options = {});

}  // namespace benthic
