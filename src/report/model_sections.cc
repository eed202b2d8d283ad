// Sections "trajectory", "coverage" and "reprojection": the sparse model and the dense cloud
// seen from above, and the reprojection errors (report/report.h).
#include <filesystem>
#include <set>

#include "benthic/core/error.h"
#include "benthic/geometry/ply.h"
#include "benthic/geometry/point_cloud.h"
#include "benthic/report/plots.h"
#include "benthic/report/rasters.h"
#include "benthic/report/html.h"
#include "sections.h"

namespace benthic::report_detail {
namespace {
namespace fs = std::filesystem;

struct CoveragePoints {
  std::vector<Eigen::Vector3d> points;
  std::vector<int> views;
  std::string source;  // what they are, for the caption
};

// dense/fused.ply with its `views` property (else its fused.ply.vis).
CoveragePoints DensePoints(const ReportInputs& in) {
  const std::string path = in.Path("dense/fused.ply");
  const PlyData ply = ReadPly(path);
  const PlyElement* vertex = ply.Find("vertex");
  const PlyProperty *x = vertex ? vertex->Find("x") : nullptr, *y = vertex ? vertex->Find("y") : nullptr,
                    *z = vertex ? vertex->Find("z") : nullptr;
  if (!x || !y || !z) throw BadInput(path + ": no vertex x, y, z");
  CoveragePoints c;
  c.source = "the dense cloud (dense/fused.ply, " + std::to_string(vertex->count) + " points)";
  for (std::size_t i = 0; i < vertex->count; ++i) c.points.emplace_back(x->values[i], y->values[i], z->values[i]);
  if (const PlyProperty* views = vertex->Find("views")) {
    for (const double v : views->values) c.views.push_back(static_cast<int>(v));
  } else if (fs::is_regular_file(path + ".vis")) {
    PointCloud cloud;
    cloud.positions = c.points;
    ReadVisibility(path + ".vis", cloud);
    for (std::size_t i = 0; i < cloud.size(); ++i) c.views.push_back(static_cast<int>(cloud.Views(i).size()));
  }
  return c;
}

// The sparse points, each point's views the distinct images of its track.
CoveragePoints SparsePoints(const Reconstruction& model) {
  CoveragePoints c;
  c.source = "the sparse points (sparse/points3D.txt, " + std::to_string(model.points.size()) +
             " points; there is no dense cloud yet)";
  for (const auto& [id, point] : model.points) {
    std::set<ImageId> images;
    for (const TrackElement& t : point.track) images.insert(t.image_id);
    c.points.push_back(point.xyz);
    c.views.push_back(static_cast<int>(images.size()));
  }
  return c;
}

std::string Legend() {
  std::string html = "<p>views:";
  for (int v = 1; v <= kViewsColours; ++v) {
    const Eigen::Vector3f c = ViewsColour(v) * 255;
    html += "<span class=\"swatch\" style=\"background: rgb(" + Num(std::round(c.x())) + ", " +
            Num(std::round(c.y())) + ", " + Num(std::round(c.z())) + ")\"></span>" +
            std::to_string(v) + (v == kViewsColours ? "+" : "");
  }
  return html + "</p>\n";
}

}  // namespace

std::string TrajectorySection(const ReportInputs& in) {
  if (!in.model) return NotAvailable(in.model_problem);
  const std::vector<PlacedFrame> placed = PlaceFrames(in.frames);
  if (placed.empty()) return NotAvailable("no frame is registered in the sparse model");
  std::vector<std::string> unregistered;
  for (const PlacedFrame& f : placed) {
    if (!f.registered) unregistered.push_back(f.name);
  }
  std::string html = "<figure id=\"trajectory-plot\">" +
                     TrajectorySvg(placed, in.view, in.options.map_size, in.unit) +
                     "<figcaption>The left (or only) camera of each of the " +
                     std::to_string(placed.size()) + " frames seen along the cameras' mean "
                     "viewing direction, in survey order from the green ring: registered frames "
                     "blue, unregistered ones red crosses placed between their registered "
                     "neighbours.</figcaption></figure>\n";
  std::string list;
  for (const std::string& name : unregistered) list += (list.empty() ? "" : ", ") + name;
  return html + "<p>unregistered frames: " +
         (unregistered.empty() ? std::string("none") : std::to_string(unregistered.size()) + " (" + Escape(list) + ")") +
         "</p>\n";
}

std::string CoverageSection(const ReportInputs& in) {
  CoveragePoints c;
  if (fs::is_regular_file(in.Path("dense/fused.ply"))) {
    c = DensePoints(in);
  } else if (in.model) {
    c = SparsePoints(*in.model);
  } else {
    return NotAvailable("no dense cloud (dense/fused.ply) and " + in.model_problem);
  }
  if (c.points.empty()) return NotAvailable(c.source + " holds no point");
  const bool has_views = c.views.size() == c.points.size();
  const RgbRaster raster = CoverageRaster(c.points, has_views ? c.views : std::vector<int>{},
                                          in.view, in.options.map_size,
                                          static_cast<std::size_t>(in.options.max_points));
  WriteRaster((fs::path(in.report_dir) / "coverage.png").string(), raster);
  const std::size_t drawn = std::min<std::size_t>(c.points.size(), in.options.max_points);
  return "<figure id=\"coverage-map\">" + Img("coverage.png", "coverage seen from above") +
         "<figcaption>" + Escape(c.source) + " seen from above" +
         (drawn < c.points.size() ? ", about " + std::to_string(drawn) + " of them drawn" : "") +
         "; each pixel coloured by the most views among its points" +
         (has_views ? "" : " (the cloud records no views: grey)") + ".</figcaption></figure>\n" +
         Legend();
}

std::string ReprojectionSection(const ReportInputs& in) {
  if (!in.model) return NotAvailable(in.model_problem);
  if (in.model->points.empty()) return NotAvailable("the sparse model has no points");
  std::vector<double> errors;
  for (const auto& [id, point] : in.model->points) errors.push_back(point.error);
  const Histogram h = BinValues(errors, 30, HistogramUpper(errors));
  return "<figure id=\"reprojection-histogram\">" +
         HistogramSvg(h, "reprojection error [px]") +
         "<figcaption>The mean reprojection error of each of the " + std::to_string(h.total) +
         " sparse points (sparse/points3D.txt), in 30 bins up to " + Num(h.upper, 4) +
         " px; the red bar holds the " + std::to_string(h.overflow) +
         " points at or above it.</figcaption></figure>\n";
}

}  // namespace benthic::report_detail
