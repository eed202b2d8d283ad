#pragma once
// The life of one stage run, the same for every stage that works in a project:
//
//   1. open the project and check every input, writing nothing: bad input found here throws
//      BadInput and leaves no trace in the project;
//   2. RecordStageRun: a 'running' row in stage_runs with the effective options and the inputs
//      digest (the stage's public <Stage>InputsDigest function, so that benthic-run can ask
//      whether a stage is up to date before running it);
//   3. the work, which returns the message of its outcome;
//   4. the outcome: 'success' with that message, 'bad-input' when the work throws BadInput (a
//      corrupt image found while working), 'failed' for anything else, with the error as the
//      message; the exception goes on to the tool runner (exit 2 or 1). A killed run stays
//      'running' with no end time.
//
// A stage whose whole output is one transaction (benthic-init writes its database beside the
// old one) records itself inside it instead (CompletedStageRun, core/tool.h).
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "benthic/core/database.h"
#include "benthic/core/error.h"

namespace benthic {

struct RunInfo;

// Steps 2 to 4 above. `work` gets the run's id (for rows that name the run that wrote them)
// and returns the outcome message.
void RecordStageRun(Database& db, const RunInfo& run, const std::string& inputs_digest,
                    const std::function<std::string(StageRunId)>& work);

// The latest successful run of `stage` in the project, if any.
std::optional<StageRunRow> LastSuccessfulRun(const Database& db, const std::string& stage);

// True when `last` succeeded with the same stage options (the options that are not shared by
// every tool: --threads, --progress and the like do not change a result), the same inputs
// digest and the same benthic version: running the stage again would redo the same work.
bool IsUpToDate(const StageRunRow& last, const std::string& options_json,
                const std::string& inputs_digest);

// True when `earlier` (whatever its outcome: a killed run's finished parts count) ran with the
// same stage options, less `ignored` (options that select which items a run does, not how, e.g.
// benthic-mvs's --image-range), the same inputs digest and the same benthic version: an item it
// wrote is what this run would write.
bool SameWork(const StageRunRow& earlier, const std::string& options_json,
              const std::string& inputs_digest, const std::vector<std::string>& ignored);

// The key of a stage's results: its stage options less `ignored`, the inputs digest and the
// benthic version that made them, as one text (JSON). Two runs with equal keys make the same
// results; SameWork compares the keys of two runs.
std::string WorkKey(const std::string& options_json, const std::string& inputs_digest,
                    const std::string& benthic_version, const std::vector<std::string>& ignored);

// A stage that resumes or reuses results it finds in the project without a run id on each
// (benthic-features' keypoints, benthic-match's pairs) keeps the key of what made them in
// benthic_meta ("work.<stage>") and, when its own run's key differs (another option, a changed
// input, another version), throws those results away instead of passing them on as done.
// KeepsWork: true when the results of `stage` in the project were made with this run's key
// (this benthic's version); a project without a stored key has none that count.
bool KeepsWork(const Database& db, const std::string& stage, const std::string& options_json,
               const std::string& inputs_digest, const std::vector<std::string>& ignored);
// Stores this run's key as that of `stage`'s results (inside the caller's transaction that
// clears the old ones).
void StoreWork(Database& db, const std::string& stage, const std::string& options_json,
               const std::string& inputs_digest, const std::vector<std::string>& ignored);
// The key stored with `stage`'s results, and its inputs digest, if any: what a later stage
// digests as its input, or compares with the current inputs of that stage (benthic-sfm: were the
// matches made from the features there now?).
std::optional<std::string> StoredWorkKey(const Database& db, const std::string& stage);
std::optional<std::string> StoredWorkInputs(const Database& db, const std::string& stage);

// The features in the project, what benthic-match consumes and benthic-sfm checks its matches
// against: the key of the features run that made them ("work.features") and each image's
// keypoint count.
std::string FeaturesDigest(const Database& db);

}  // namespace benthic
