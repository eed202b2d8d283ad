// errors.ply: the aligned model with its vertices coloured by their error.
#include <cmath>
#include <sstream>

#include "benthic/eval/colour_map.h"
#include "benthic/eval/report.h"

namespace benthic {

void WriteErrorsPly(const std::string& path, const Model& aligned_model,
                    const std::vector<double>& vertex_errors, double clip) {
  TriangleMesh coloured;
  coloured.vertices = aligned_model.vertices;
  coloured.faces = aligned_model.faces;
  coloured.colours.resize(coloured.vertices.size());
  for (std::size_t i = 0; i < coloured.vertices.size(); ++i) {
    coloured.colours[i] = std::isnan(vertex_errors[i]) ? Eigen::Vector3f::Constant(128.f / 255)
                                                       : ErrorColour(vertex_errors[i], clip);
  }
  std::ostringstream scale;
  scale << "benthic-eval errors: vertex colour = distance to the ground truth, blue 0 m, cyan "
        << clip / 4 << " m, green " << clip / 2 << " m, yellow " << 3 * clip / 4 << " m, red >= "
        << clip << " m; grey = cropped out; coordinates in the ground truth's frame";
  WriteMeshPly(path, coloured, {scale.str()});
}

}  // namespace benthic
