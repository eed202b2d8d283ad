#pragma once
// The study's steps (private to study): the surveys made, each row's config, the rows of
// benthic's pipeline and of the peers, and the programs they run.
#include <string>
#include <vector>

#include "benthic/core/tool.h"
#include "benthic/study/study.h"

namespace benthic::study_detail {

// A survey's files, made by benthic-synth or the user's own.
struct SurveyFiles {
  std::string left, right, calibration, true_calibration, gt;
  std::string scale_bars;  // "" when the survey has none
  std::string error;  // why the survey could not be made ("" when it was)
};

// BadInput naming the study file and the survey when benthic-synth refuses a synthetic
// survey's options (asked with --dump-config, which renders nothing).
void CheckSurveyOptions(const Study& study);

// A synthetic survey rendered into <out>/surveys/<slug>/ unless the one there was rendered
// with the same options (its key in <out>/surveys/<slug>.key); the user's own as given.
SurveyFiles PrepareSurvey(const Study& study, const StudySurvey& survey,
                          const ToolContext& context);

// The row's config file, <out>/configs/<slug>.yaml: the system's pipeline with the study's
// evaluation settings in its eval section (and in its sfm section `sfm_import`, when given, as
// import-colmap, and `scale_bars` as scale-bars); rewritten only when its bytes change, so that
// an unchanged row stays up to date.
std::string WriteRowConfig(const Study& study, const StudySystem& system, const std::string& slug,
                           const std::string& sfm_import = "", const std::string& scale_bars = "");

// A row of benthic's pipeline (run/run.h) in its own project, <out>/runs/<slug>/.
StudyRow RunPipelineRow(const Study& study, const StudySystem& system, const SurveyFiles& survey,
                        StudyRow row, const ToolContext& context);
// COLMAP's feature extraction, sequential matching and mapper on the left images, then
// benthic's dense stages on its model.
StudyRow RunColmapRow(const Study& study, const StudySystem& system, const SurveyFiles& survey,
                      StudyRow row, const ToolContext& context);
// OpenMVS's CPU pipeline on the COLMAP row's undistorted workspace, when BENTHIC_PEERS holds it.
StudyRow RunOpenMvsRow(const Study& study, const StudySystem& system, const SurveyFiles& survey,
                       const StudyRow& colmap_row, StudyRow row, const ToolContext& context);

// A peer's row in benthic's pipeline: before the peer (`imported` false), init and colour in
// row.project; after it, from sfm (importing the COLMAP model in `model`) to the measured
// product and its eval.
bool RunImportPipeline(const Study& study, const StudySystem& system, const SurveyFiles& survey,
                       const std::string& model, bool imported, StudyRow& row,
                       const ToolContext& context);

struct ProgramResult {
  int exit_code = 0;
  std::string last_error;  // the last line it wrote that says "error", else its last line
};
// Runs `argv` with everything it prints appended to `log` (after a header with the command);
// nothing on the terminal.
ProgramResult RunLogged(const std::vector<std::string>& argv, const std::string& log);

// The program `program` on PATH (its path), or "".
std::string OnPath(const std::string& program);
// The first line `colmap -h` prints ("COLMAP 3.8 -- ..."): its version.
std::string ColmapVersion(const std::string& colmap);

// The text of a small file, "" when it does not exist.
std::string ReadText(const std::string& path);
// Writes `text` to `path` atomically unless it holds those bytes already.
void WriteIfChanged(const std::string& path, const std::string& text);

}  // namespace benthic::study_detail
