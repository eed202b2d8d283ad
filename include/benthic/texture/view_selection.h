#pragma once
// View selection (step 5 of texture.h): one view per face, so that each face gets a close,
// frontal, sharp view and neighbouring faces mostly share theirs (fewer seams).
//
// A Markov random field over the faces (alpha_expansion.h): the labels are the views, a face's
// candidates its views that passed visibility and the photo-consistency test (the best
// `max_views`), with the data cost 1 - quality / (the face's best quality) in [0, 1); the Potts
// term costs `smoothness` for each face edge between two faces of different views. A face no
// view sees gets no view (it is left untextured).
//
// Why alpha-expansion with Boykov-Kolmogorov max-flow rather than loopy belief propagation: the
// Potts energy is a metric, for which each expansion move is an exact minimum cut and the result
// is within a known factor (2) of the optimum; it converges in a few sweeps, needs memory for one
// expansion's graph only, and its result does not depend on a message schedule or damping. A
// survey's faces have tens of candidate views among hundreds of labels, so each expansion's
// graph holds only the faces that list its label.
#include <vector>

#include "benthic/texture/face_graph.h"
#include "benthic/texture/observations.h"

namespace benthic {

struct ViewSelectionOptions {
  double smoothness = 0.3;
  int max_views = 10;
  int max_sweeps = 10;
};

struct ViewSelection {
  std::vector<int> labels;  // per face: its view, -1 none
  double energy = 0;
  int sweeps = 0;
  std::size_t untextured = 0;  // faces without a view
};

ViewSelection SelectViews(const FaceObservations& observations, const FaceGraph& graph,
                          int views, const ViewSelectionOptions& options);

}  // namespace benthic
