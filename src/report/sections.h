#pragma once
// The report's sections (private to report): what each reads from the project and the HTML it
// gives. report/report.h lists them in order.
#include <optional>
#include <string>
#include <vector>

#include "benthic/core/project.h"
#include "benthic/model/reconstruction.h"
#include "benthic/report/plots.h"
#include "benthic/report/report.h"
#include "benthic/report/top_view.h"

namespace benthic::report_detail {

// What several sections share, read once.
struct ReportInputs {
  std::string project;     // the project folder
  std::string report_dir;  // <project>/report
  const ReportOptions& options;
  Project& db;
  std::optional<Reconstruction> model;  // sparse/, when it could be read
  std::string model_problem;            // why not, otherwise
  std::vector<SurveyFrame> frames;      // the database's frames in order, with their centres
  TopView view;                         // the registered cameras' view (top_view.h)
  std::string unit;                     // "m" (stereo), "model units" (mono)

  std::string Path(const std::string& relative) const;  // <project>/<relative>
};

// Reads the model and the frames, and sets the view.
ReportInputs LoadInputs(const std::string& project, Project& db, const ReportOptions& options);

// Each section's body (HTML). A section whose input is missing says "not available: why"
// (NotAvailable); a BadInput thrown while reading its input is shown so too.
std::string SurveySection(const ReportInputs& in);        // survey_section.cc
std::string StagesSection(const ReportInputs& in);        // stages_section.cc
std::string TrajectorySection(const ReportInputs& in);    // model_sections.cc
std::string CoverageSection(const ReportInputs& in);      // model_sections.cc
std::string ReprojectionSection(const ReportInputs& in);  // model_sections.cc
std::string ThumbnailsSection(const ReportInputs& in);    // image_sections.cc
std::string ProductsSection(const ReportInputs& in);      // products_section.cc
std::string MeshViewSection(const ReportInputs& in);      // image_sections.cc
std::string GroundTruthSection(const ReportInputs& in);   // products_section.cc

// An <img> of a PNG in report/ (a path relative to the page), with its alt text.
std::string Img(const std::string& relative, const std::string& alt);

}  // namespace benthic::report_detail
