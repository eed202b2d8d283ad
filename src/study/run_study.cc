// RunStudy: every system on every survey, in turn (study/study.h).
#include <filesystem>
#include <set>

#include "benthic/core/error.h"
#include "benthic/core/logging.h"
#include "benthic/core/progress.h"
#include "benthic/core/project_lock.h"
#include "study_detail.h"

namespace benthic {
namespace {
namespace fs = std::filesystem;
using namespace study_detail;

// Every row's name, refused before anything runs when two rows would share a folder.
void CheckRowFolders(const Study& study) {
  std::set<std::string> slugs;
  for (const StudySurvey& survey : study.surveys) {
    for (const StudySystem& system : study.systems) {
      const std::string name = survey.name + " " + system.name;
      if (!slugs.insert(Slug(name)).second) {
        throw BadInput(study.path + ": two rows would share the folder " + Slug(name) +
                       " (rename a survey or a system)");
      }
    }
  }
}

StudyRow RunRow(const Study& study, const StudySystem& system, const SurveyFiles& files,
                const std::vector<StudyRow>& survey_rows, StudyRow row,
                const ToolContext& context) {
  if (system.peer == "colmap") return RunColmapRow(study, system, files, row, context);
  if (system.peer == "openmvs") {
    StudyRow colmap_row;
    for (const StudyRow& r : survey_rows) {
      for (const StudySystem& s : study.systems) {
        if (s.name == r.system && s.peer == "colmap" && !r.metrics.empty()) colmap_row = r;
      }
    }
    return RunOpenMvsRow(study, system, files, colmap_row, row, context);
  }
  return RunPipelineRow(study, system, files, row, context);
}

}  // namespace

std::vector<StudyRow> RunStudy(const Study& study, const ToolContext& context) {
  CheckRowFolders(study);
  CheckSurveyOptions(study);
  const ProjectLock lock(study.out, "benthic-run study", /*create=*/true);
  fs::create_directories(fs::path(study.out) / "logs");
  std::vector<StudyRow> rows;
  Progress progress(context.progress, "study", "rows",
                    study.surveys.size() * study.systems.size());
  for (const StudySurvey& survey : study.surveys) {
    SurveyFiles files;
    try {
      files = PrepareSurvey(study, survey, context);
    } catch (const std::exception& e) {  // its rows fail; the next survey goes on
      files.error = e.what();
    }
    std::vector<StudyRow> survey_rows;
    for (const StudySystem& system : study.systems) {
      StudyRow row;
      row.survey = survey.name;
      row.system = system.name;
      row.name = survey.name + " " + system.name;
      spdlog::info("study: row {} of {}: {}", rows.size() + survey_rows.size() + 1,
                   study.surveys.size() * study.systems.size(), row.name);
      if (!files.error.empty()) {
        row.outcome = "failed";
        row.reason = "survey " + survey.name + ": " + files.error;
      } else {
        try {
          row = RunRow(study, system, files, survey_rows, row, context);
        } catch (const BadInput& e) {  // this row's inputs: the next row goes on
          row.outcome = "failed";
          row.reason = e.what();
          row.bad_input = true;
        } catch (const std::exception& e) {
          row.outcome = "failed";
          row.reason = e.what();
        }
      }
      if (row.outcome == "failed") spdlog::error("study: {} failed: {}", row.name, row.reason);
      if (row.outcome == "not run") spdlog::warn("study: {} not run: {}", row.name, row.reason);
      survey_rows.push_back(row);
      if (row.outcome == "ok" || row.outcome == "failed") {  // the table so far, as it stands
        std::vector<StudyRow> so_far = rows;
        so_far.insert(so_far.end(), survey_rows.begin(), survey_rows.end());
        WriteStudyOutputs(study, so_far);
      }
      progress.Advance();
    }
    rows.insert(rows.end(), survey_rows.begin(), survey_rows.end());
  }
  WriteStudyOutputs(study, rows);
  return rows;
}

}  // namespace benthic
