#pragma once
// benthic-run study FILE.yaml: the mono-vs-stereo study as a user command (docs/study.md).
//
// A study file names surveys (benthic-synth scenes and rigs, or the user's own images with a
// ground-truth mesh), systems (benthic stereo and mono pipelines, peers) and the evaluation
// settings. Every system runs on every survey through benthic-run's pipeline (run/run.h), each
// row in its own project, and every final mesh is evaluated by benthic-eval against the
// survey's ground truth with the same settings. The outputs, in the study's folder:
//   table.md, table.csv   one row per survey and system (the published table's Mean and Std
//                         Dev, then RMS, P95, F-scores, the fitted scale), with what was not
//                         run and why
//   figures/              each row's error heatmap (one view and one colour scale for every
//                         row) and histogram.svg (every row's distribution on one plot)
//   index.html            the table, the figures, a link to each run's report
//   study.json            the settings, seeds and versions, and every row's outcome
//   surveys/, runs/, peers/, configs/, logs/   what the rows were made from
// Each survey, each peer's work and each pipeline stage is reused when nothing it depends on
// changed, so a second run with nothing changed redoes nothing.
#include <string>
#include <utility>
#include <vector>

#include "benthic/core/options.h"
#include "benthic/core/tool.h"

namespace benthic {

struct StudySurvey {
  std::string name;  // the first word of its rows' names: "high-end"
  // benthic-synth's options (long names without "--", in the file's order); empty for the
  // user's own survey, which gives the files below (paths resolved against the study file).
  std::vector<std::pair<std::string, std::string>> synth;
  std::string left, right, calibration, true_calibration, gt;
  std::string scale_bars;  // the user's scale-bar file (benthic-sfm --scale-bars), optional
  bool IsSynthetic() const { return !synth.empty(); }
};

struct StudySystem {
  std::string name;                   // the rest of its rows' names: "stereo"
  std::string peer;                   // "" (benthic's pipeline), colmap or openmvs
  std::string pipeline;               // a pipeline config (configs/pipelines/), resolved
  std::string images = "stereo";      // stereo (left and right) or left (a monocular survey)
  std::string calibration = "given";  // given (calibration.yaml) or true (the true one)
  std::string scale;                  // eval's scale: fixed or free; "" = fixed for stereo
                                      // images, free for left
  bool scale_bars = false;            // benthic-sfm gets the survey's scale bars
  std::string EvalScale() const;
};

struct StudyEvaluation {
  std::string until = "mesh";     // the stage whose product is measured: mesh or texture
  std::string crop = "gt-bbox";   // benthic-eval's --crop
  double clip = 0.12;             // metres: the colour scale's top, for every row
  int bins = 60;                  // the histograms' bins between 0 and the clip
  std::string thresholds = "5,10,20";  // millimetres: the F-score thresholds
};

struct Study {
  std::string path;   // the study file
  std::string out;    // the study's folder
  double scale = 1;   // benthic-synth's --scale for every synthetic survey
  int frames = 0;     // benthic-synth's --frames (0: its default for the scale)
  std::vector<StudySurvey> surveys;
  std::vector<StudySystem> systems;
  StudyEvaluation evaluation;
};

// benthic-run study's own options: the study file (a bare word) and the overrides.
struct StudyOptions {
  std::vector<std::string> file;
  double scale = 0;  // 0: the file's
  int frames = -1;   // -1: the file's
  std::string out;   // "": the file's

  void Register(OptionRegistry& registry);
  void Check() const;  // exactly one file
};

// The study file with the options' overrides applied. BadInput naming the file and line for:
// a missing or unreadable file, YAML that is not a mapping, an unknown key or value, no
// surveys or no systems, two with one name, a survey that is both synthetic and the user's or
// lacks a ground truth, a pipeline file that does not exist.
Study ReadStudy(const std::string& path, const StudyOptions& overrides);

struct StudyRow {
  std::string name;     // "<survey> <system>"
  std::string survey, system;
  std::string project;  // the row's project folder ("" for a peer that has none)
  std::string outcome;  // ok, up to date, failed, not run
  std::string reason;   // why it failed or was not run
  bool bad_input = false;  // it failed on bad input (a stage's exit 2, a file it could not use)
  double seconds = 0;
  std::string metrics;  // its benthic-eval metrics.json, when it was measured
  std::string heatmap;  // and heatmap.png
};

// Runs every row in turn (going on past a row that fails) and returns them in table order
// (survey by survey, the systems in the file's order), writing the outputs
// (WriteStudyOutputs) after each row that ran (so that a study stopped part-way has the table
// so far) and at the end.
// Holds the study folder's lock (core/project_lock.h) throughout. Before any row runs,
// BadInput when benthic-synth refuses a survey's options or two rows would share a folder.
// `context` carries the common options; its project is ignored.
std::vector<StudyRow> RunStudy(const Study& study, const ToolContext& context);

// Writes table.md, table.csv, figures/, index.html and study.json into the study's folder,
// each atomically, from the rows' metrics.
void WriteStudyOutputs(const Study& study, const std::vector<StudyRow>& rows);

// "high-end stereo, true calibration" -> "high-end-stereo-true-calibration": a folder name.
std::string Slug(const std::string& name);

}  // namespace benthic
