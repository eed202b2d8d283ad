// benthic-run's options and the pipeline's stage names.
#include <algorithm>

#include "benthic/core/error.h"
#include "benthic/run/run.h"

namespace benthic {

const std::vector<std::string>& PipelineStageNames() {
  static const std::vector<std::string> names = {"init", "colour", "features", "match", "sfm",
                                                 "mvs",  "mesh",   "texture",  "eval"};
  return names;
}

namespace {

void RegisterStageRange(OptionRegistry& r, std::string* from, std::string* until) {
  r.AddChoice("from", from, PipelineStageNames(),
              "the first stage to consider; the ones before it are left as they are");
  std::vector<std::string> until_choices = PipelineStageNames();
  until_choices.insert(until_choices.begin(), "auto");
  r.AddChoice("until", until, until_choices,
              "the last stage to run (then eval, with --gt); auto: texture");
}

}  // namespace

void RunOptions::Register(OptionRegistry& r) {
  r.Add("left", &left, "benthic-init's --left: the left images (a folder or a glob)");
  r.Add("right", &right, "benthic-init's --right: the right images");
  r.Add("images", &images, "benthic-init's --images: a mono survey's images");
  r.Add("calibration", &calibration, "benthic-init's --calibration: the calibration file(s)");
  r.Add("gt", &gt, "a ground-truth mesh: the run ends with benthic-eval of its furthest product "
                   "(the textured mesh, else the mesh, the dense or the sparse cloud) against it");
  RegisterStageRange(r, &from, &until);
}

void RunOptions::Check() const {
  if (!left.empty() != !right.empty()) {
    throw BadInput("--left and --right go together (a stereo survey); --images is a mono one");
  }
  if (!images.empty() && !left.empty()) {
    throw BadInput("--images (mono) and --left/--right (stereo) exclude each other");
  }
  if ((until == "eval" || from == "eval") && gt.empty()) {
    throw BadInput("--" + std::string(from == "eval" ? "from" : "until") +
                   " eval needs --gt: the ground-truth mesh to measure against");
  }
  const auto& names = PipelineStageNames();
  const auto index = [&](const std::string& s) {
    return std::find(names.begin(), names.end(), s) - names.begin();
  };
  if (until != "auto" && index(from) > index(until)) {
    throw BadInput("--from " + from + " comes after --until " + until);
  }
}

void BatchOptions::Register(OptionRegistry& r) {
  r.Add("file", &file, "the batch file: the dives and the pipeline config (docs/run.md)")
      .positional = true;
  RegisterStageRange(r, &from, &until);
}

void BatchOptions::Check() const {
  if (file.size() != 1) {
    throw BadInput("benthic-run batch takes one batch file (got " + std::to_string(file.size()) +
                   ")");
  }
}

}  // namespace benthic
