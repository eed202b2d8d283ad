// The report's page: the inputs read once, the sections in order, one atomic write
// (report/report.h).
#include <filesystem>

#include "benthic/core/atomic_file.h"
#include "benthic/core/error.h"
#include "benthic/core/logging.h"
#include "benthic/core/version.h"
#include "benthic/model/colmap_model.h"
#include "benthic/report/html.h"
#include "sections.h"

namespace benthic {
namespace report_detail {
namespace fs = std::filesystem;

std::string ReportInputs::Path(const std::string& relative) const {
  return (fs::path(project) / relative).string();
}

std::string Img(const std::string& relative, const std::string& alt) {
  return "<img src=\"" + Escape(relative) + "\" alt=\"" + Escape(alt) + "\">";
}

ReportInputs LoadInputs(const std::string& project, Project& db, const ReportOptions& options) {
  ReportInputs in{project, (fs::path(project) / "report").string(), options, db, {}, "", {}, {},
                  db.Mode() == "stereo" ? "m" : "model units"};
  const fs::path sparse = fs::path(project) / "sparse";
  if (!fs::is_regular_file(sparse / "images.txt")) {
    in.model_problem = "there is no sparse model yet (sparse/images.txt: benthic-sfm writes it)";
  } else {
    try {
      in.model = ReadColmapModel(sparse.string());
    } catch (const BadInput& e) {
      in.model_problem = e.what();
    }
  }
  std::map<ImageId, std::string> names;
  for (const ImageRow& image : db.Db().ReadImages()) names[image.image_id] = image.name;
  std::vector<Rigid3d> poses;
  for (const FrameRow& frame : db.Db().ReadFrames()) {
    SurveyFrame f{names[frame.left_image_id], std::nullopt};
    if (in.model) {
      const auto it = in.model->images.find(frame.left_image_id);
      if (it != in.model->images.end()) {
        f.centre = CentreOf(it->second.cam_from_world);
        poses.push_back(it->second.cam_from_world);
      }
    }
    in.frames.push_back(std::move(f));
  }
  in.view = TopViewOfCameras(poses);
  return in;
}

namespace {



struct SectionSpec {
  const char* id;
  const char* title;
  std::string (*make)(const ReportInputs&);
};
constexpr SectionSpec kSections[] = {
    {"survey", "The survey", SurveySection},
    {"stages", "The stages", StagesSection},
    {"trajectory", "The camera trajectory", TrajectorySection},
    {"coverage", "Coverage", CoverageSection},
    {"reprojection", "Reprojection errors", ReprojectionSection},
    {"thumbnails", "Images", ThumbnailsSection},
    {"products", "Dense cloud and mesh", ProductsSection},
    {"mesh-view", "The mesh from above", MeshViewSection},
    {"ground-truth", "Against the ground truth", GroundTruthSection}};

std::string Page(const std::string& project, const std::vector<std::string>& bodies) {
  const std::string name = fs::absolute(project).lexically_normal().filename().string();
  std::string html = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
                     "<title>Survey report: " + Escape(name) + "</title>\n<style>" + PageStyle() +
                     "</style>\n</head>\n<body>\n<h1>Survey report: " + Escape(name) + "</h1>\n"
                     "<p>Project " + Escape(fs::absolute(project).lexically_normal().string()) +
                     ", written " + Escape(UtcNowIso8601()) + " by benthic " + kVersion +
                     ".</p>\n<nav>";
  for (const SectionSpec& s : kSections) {
    html += "<a href=\"#" + std::string(s.id) + "\">" + Escape(s.title) + "</a>";
  }
  html += "</nav>\n";
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    html += "<section id=\"" + std::string(kSections[i].id) + "\">\n<h2>" +
            std::to_string(i + 1) + ". " + Escape(kSections[i].title) + "</h2>\n" + bodies[i] +
            "</section>\n";
  }
  return html + "<script>" + ImageCheckScript() + "</script>\n</body>\n</html>\n";
}

}  // namespace
}  // namespace report_detail

const std::vector<std::string>& ReportSectionIds() {
  static const std::vector<std::string> ids = [] {
    std::vector<std::string> v;
    for (const report_detail::SectionSpec& s : report_detail::kSections) v.push_back(s.id);
    return v;
  }();
  return ids;
}

void ReportOptions::Register(OptionRegistry& r) {
  r.Add("thumbnail-width", &thumbnail_width, "the width of each thumbnail, pixels").Range(16, 1024);
  r.Add("map-size", &map_size, "the longer side of the coverage map and the mesh view, pixels")
      .Range(64, 4096);
  r.Add("max-points", &max_points, "the coverage map draws at most this many points (evenly)")
      .AtLeast(1);
}

std::string WriteReport(const std::string& project, const ReportOptions& options,
                        ProgressSink& progress) {
  using namespace report_detail;
  Project db = Project::Open(project);
  const fs::path dir = fs::path(project) / "report";
  CheckDirectoryCanBeWritten(dir.string());
  fs::create_directories(dir / "thumbs");
  Progress sections_done(progress, "report", "sections", std::size(kSections));
  const ReportInputs in = LoadInputs(project, db, options);
  std::vector<std::string> bodies;
  for (const SectionSpec& section : kSections) {
    try {
      bodies.push_back(section.make(in));
    } catch (const BadInput& e) {  // an input that exists but cannot be read
      bodies.push_back(NotAvailable(e.what()));
    }
    spdlog::debug("report: section {} written", section.id);
    sections_done.Advance();
  }
  const std::string page = (dir / "index.html").string();
  WriteFileAtomic(page, Page(project, bodies));
  return fs::absolute(page).lexically_normal().string();
}

}  // namespace benthic
