// The study file: the preset, the overrides, and every kind of bad file named with its line.
#include <gtest/gtest.h>

#include "benthic/study/study.h"
#include "testing/testing.h"

namespace benthic {
namespace {

using namespace benthic::testing;

const std::string kPreset = std::string(BENTHIC_SOURCE_DIR) + "/configs/studies/tank.yaml";

TEST(StudyFile, ThePresetHoldsBothRigsAndEverySystem) {
  const Study study = ReadStudy(kPreset, {});
  EXPECT_EQ(study.out, "study-tank");
  EXPECT_EQ(study.scale, 1);
  EXPECT_EQ(study.frames, 0);
  ASSERT_EQ(study.surveys.size(), 2u);
  EXPECT_EQ(study.surveys[0].name, "low-cost");
  EXPECT_TRUE(study.surveys[0].IsSynthetic());
  EXPECT_EQ(study.surveys[1].synth[1], std::make_pair(std::string("rig"), std::string("highend")));
  ASSERT_EQ(study.systems.size(), 6u);
  EXPECT_EQ(study.systems[0].EvalScale(), "fixed");  // stereo: metric
  EXPECT_EQ(study.systems[1].EvalScale(), "free");   // mono: the scale is fitted
  EXPECT_EQ(study.systems[2].calibration, "true");
  EXPECT_TRUE(study.systems[3].scale_bars);
  EXPECT_FALSE(study.systems[0].scale_bars);
  EXPECT_EQ(study.systems[4].peer, "colmap");
  EXPECT_EQ(study.systems[4].images, "left");
  EXPECT_EQ(study.systems[4].EvalScale(), "free");
  EXPECT_EQ(study.systems[5].peer, "openmvs");
  // Pipelines resolve against the study file's folder.
  EXPECT_EQ(study.systems[0].pipeline,
            std::string(BENTHIC_SOURCE_DIR) + "/configs/pipelines/stereo.yaml");
  EXPECT_EQ(study.evaluation.until, "mesh");
  EXPECT_DOUBLE_EQ(study.evaluation.clip, 0.12);
}

TEST(StudyFile, OptionsOverrideTheSurveySizeAndTheFolder) {
  StudyOptions o;
  o.scale = 0.25;
  o.frames = 6;
  o.out = "quick";
  const Study study = ReadStudy(kPreset, o);
  EXPECT_EQ(study.scale, 0.25);
  EXPECT_EQ(study.frames, 6);
  EXPECT_EQ(study.out, "quick");
}

TEST(StudyFile, RowNamesMakeFolderNames) {
  EXPECT_EQ(Slug("high-end stereo, true calibration"), "high-end-stereo-true-calibration");
  EXPECT_EQ(Slug("Low-cost COLMAP mono"), "low-cost-colmap-mono");
  EXPECT_EQ(Slug("..."), "row");
}

// The message of ReadStudy on a file holding `text`.
std::string ErrorOf(const ScratchDir& dir, const std::string& text) {
  WriteTextFile(dir / "s.yaml", text);
  return BadInputMessage([&] { ReadStudy(dir / "s.yaml", {}); });
}

TEST(StudyFile, BadFilesAreNamedWithTheirLine) {
  ScratchDir dir;
  const std::string surveys = "surveys:\n  - name: a\n    synth: {scene: tank}\n";
  const std::string systems = "systems:\n  - name: stereo\n";
  struct Case {
    std::string text, expected;
  };
  const std::vector<Case> cases = {
      {"", "must be a mapping"},
      {"surveys: [\n", "not valid YAML"},
      {systems, "has no surveys"},
      {surveys, "has no systems"},
      {surveys + systems + "colour: red\n", "s.yaml:6: unknown key 'colour'"},
      {surveys + "systems:\n  - name: x\n    peer: metashape\n",
       "s.yaml:6: 'peer' is 'metashape'; it must be one of colmap, openmvs"},
      {surveys + "systems:\n  - name: x\n    pipeline: missing.yaml\n", "missing.yaml does not exist"},
      {"surveys:\n  - name: a\n    synth: {scene: tank, scale: 2}\n" + systems,
       "'synth' cannot set 'scale'"},
      {"surveys:\n  - name: a\n    synth: {scene: tank}\n    gt: m.ply\n" + systems,
       "both benthic-synth's"},
      {"surveys:\n  - name: a\n    left: l/\n" + systems, "needs 'synth'"},
      {surveys + "  - name: a\n    synth: {rig: lowcost}\n" + systems, "two surveys are named 'a'"},
      {surveys + systems + "evaluation:\n  clip: -1\n", "s.yaml:7: 'clip' must be above 0"},
      {surveys + systems + "evaluation:\n  clip: far\n", "'clip' must be a number"},
      {surveys + systems + "scale: 9\n", "'scale' must be in (0, 4]"},
      {surveys + "systems:\n  - images: left\n", "a system needs a 'name'"},
      {surveys + "systems:\n  - name: x\n    peer: colmap\n    scale-bars: true\n",
       "'scale-bars' is for benthic's systems"},
      {surveys + "systems:\n  - name: x\n    scale-bars: yes please\n", "'scale-bars' is 'yes please'"},
      {surveys + systems + "evaluation:\n  clip: 0.1\n  clip: 0.2\n",
       "s.yaml:8: 'clip' is given twice here"},
      {surveys + systems + "systems:\n  - name: mono\n", "s.yaml:6: 'systems' is given twice"},
      {surveys + systems + "? [a, b]\n: 1\n", "s.yaml:6: a key that is not a name"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.text);
    const std::string message = ErrorOf(dir, c.text);
    EXPECT_NE(message.find(c.expected), std::string::npos) << message;
  }
  EXPECT_NE(BadInputMessage([&] { ReadStudy(dir / "none.yaml", {}); }).find("none.yaml: cannot read"),
            std::string::npos);
}

}  // namespace
}  // namespace benthic
