// Sections "products" (the sparse, dense, mesh and texture figures) and "ground-truth"
// (benthic-eval's results in eval/) (report/report.h).
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <type_traits>

#include "benthic/core/error.h"
#include "benthic/core/atomic_file.h"
#include "benthic/geometry/ply.h"
#include "benthic/report/html.h"
#include "sections.h"

namespace benthic::report_detail {
namespace {
namespace fs = std::filesystem;

std::string ReadAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

nlohmann::json ReadJson(const std::string& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in, nullptr, /*allow_exceptions=*/false);
}

// A PLY file's counts from its header: "N vertices, M faces; properties x, y, ...".
std::string PlyFigures(const std::string& path) {
  const PlyData header = ReadPlyHeader(path);
  std::string text;
  for (const PlyElement& e : header.elements) {
    const std::string name = e.name == "vertex" ? "vertices" : e.name == "face" ? "faces" : e.name;
    text += (text.empty() ? "" : ", ") + std::to_string(e.count) + " " + name;
  }
  if (const PlyElement* vertex = header.Find("vertex")) {
    std::string properties;
    for (const PlyProperty& p : vertex->properties) properties += (properties.empty() ? "" : " ") + p.name;
    text += "; vertex properties: " + properties;
  }
  return text;
}

std::vector<std::string> ProductRow(const ReportInputs& in, const std::string& what,
                                    const std::string& relative) {
  const std::string path = in.Path(relative);
  if (!fs::is_regular_file(path)) return {what, relative, "not available: not made yet"};
  try {
    return {what, relative, PlyFigures(path)};
  } catch (const BadInput& e) {
    return {what, relative, std::string("not available: ") + e.what()};
  }
}

std::vector<std::string> SparseRow(const ReportInputs& in) {
  const nlohmann::json s = ReadJson(in.Path("sparse/statistics.json"));
  if (!s.is_object()) return {"sparse model", "sparse/", "not available: " + in.model_problem};
  return {"sparse model", "sparse/statistics.json",
          std::to_string(s.value("images", 0)) + " images, " + std::to_string(s.value("points", 0)) +
              " points, " + std::to_string(s.value("observations", 0)) +
              " observations, mean track length " + Num(s.value("mean_track_length", 0.0), 4) +
              ", mean reprojection error " + Num(s.value("mean_reprojection_px", 0.0), 4) + " px"};
}

std::vector<std::string> TextureRow(const ReportInputs& in) {
  const fs::path obj = in.Path("texture/mesh.obj");
  if (!fs::is_regular_file(obj)) return {"textured mesh", "texture/mesh.obj", "not available: not made yet"};
  std::size_t textures = 0;
  for (const auto& entry : fs::directory_iterator(obj.parent_path())) {
    textures += entry.path().extension() == ".png" ? 1 : 0;
  }
  return {"textured mesh", "texture/mesh.obj",
          Num(static_cast<double>(fs::file_size(obj)) / 1e6, 3) + " MB, " +
              std::to_string(textures) + " texture images (PNG)"};
}

// `m[key]`, or null when `m` is not an object or has no such key (a const json's operator[]
// on a missing key is undefined behaviour).
const nlohmann::json& Member(const nlohmann::json& m, const char* key) {
  static const nlohmann::json kNone;
  if (!m.is_object()) return kNone;
  const auto it = m.find(key);
  return it == m.end() ? kNone : *it;
}

// `m[key]` as `fallback`'s type, or `fallback` when it is absent or of another type.
template <typename T>
T ValueOr(const nlohmann::json& m, const char* key, T fallback) {
  const nlohmann::json& v = Member(m, key);
  if constexpr (std::is_same_v<T, std::string>) {
    return v.is_string() ? v.get<std::string>() : fallback;
  } else {
    return v.is_number() ? v.get<T>() : fallback;
  }
}

// A few figures of metrics.json that table.md does not hold.
std::string EvalLines(const nlohmann::json& m) {
  const std::string unknown = "?";
  std::string html = "<ul>\n<li>model " + Escape(ValueOr(Member(m, "model"), "path", unknown)) +
                     " (" + Escape(ValueOr(Member(m, "model"), "kind", unknown)) + ") against " +
                     Escape(ValueOr(Member(m, "gt"), "path", unknown)) + "</li>\n";
  const nlohmann::json& poses = Member(m, "poses");
  if (poses.is_object()) {
    html += "<li>camera positions after alignment: mean error " +
            Num(ValueOr(Member(poses, "position_m"), "mean", 0.0), 4) + " m over " +
            std::to_string(ValueOr(poses, "cameras", 0)) + " cameras</li>\n";
  }
  const nlohmann::json& visible = Member(m, "gt_visible");
  if (visible.is_object()) {
    html += "<li>ground truth seen by the survey's cameras: " +
            Num(100 * ValueOr(visible, "kept_share", 0.0), 3) + " % of its samples</li>\n";
  }
  return html + "</ul>\n";
}

}  // namespace

std::string ProductsSection(const ReportInputs& in) {
  const std::vector<std::vector<std::string>> rows = {
      SparseRow(in), ProductRow(in, "dense cloud", "dense/fused.ply"),
      ProductRow(in, "mesh", "mesh/mesh.ply"), TextureRow(in),
      ProductRow(in, "mesh with vertex colours", "texture/mesh-colours.ply")};
  return "<p>Counts from each file's header (vertex: points or mesh vertices; face: "
         "triangles).</p>\n" + Table({"product", "file", "figures"}, rows);
}

std::string GroundTruthSection(const ReportInputs& in) {
  const std::string metrics = in.Path("eval/metrics.json");
  if (!fs::is_regular_file(metrics)) {
    return NotAvailable("no evaluation against a ground truth (eval/metrics.json): benthic-run "
                        "--gt MESH runs benthic-eval");
  }
  const nlohmann::json m = ReadJson(metrics);
  if (!m.is_object()) throw BadInput(metrics + ": not valid JSON");
  std::string html = EvalLines(m);
  const std::string table = MarkdownTable(ReadAll(in.Path("eval/table.md")));
  html += table.empty() ? NotAvailable("eval/table.md is missing") : table;
  const std::string svg = ReadAll(in.Path("eval/histogram.svg"));
  const std::size_t start = svg.find("<svg");
  html += start == std::string::npos
              ? NotAvailable("eval/histogram.svg is missing")
              : "<figure id=\"eval-histogram\">" + svg.substr(start) +
                    "<figcaption>The distances from the model to the ground truth "
                    "(eval/histogram.svg).</figcaption></figure>\n";
  const std::string heatmap = in.Path("eval/heatmap.png");
  if (!fs::is_regular_file(heatmap)) return html + NotAvailable("eval/heatmap.png is missing");
  WriteFileAtomic((fs::path(in.report_dir) / "eval-heatmap.png").string(), ReadAll(heatmap));
  return html + "<figure id=\"eval-heatmap\">" + Img("eval-heatmap.png", "the model coloured by its error") +
         "<figcaption>The aligned model seen from above, coloured by its distance to the ground "
         "truth (eval/heatmap.png, in the ground truth's frame).</figcaption></figure>\n";
}

}  // namespace benthic::report_detail
