// One stage run's record and the up-to-date question (stage_run.h).
#include "benthic/core/stage_run.h"

#include <nlohmann/json.hpp>

#include "benthic/core/digest.h"
#include "benthic/core/tool.h"
#include "benthic/core/version.h"

namespace benthic {
namespace {

// Ends the row without letting a second error hide the first one.
void EndQuietly(Database& db, StageRunId id, const std::string& outcome,
                const std::string& message) {
  try {
    db.EndStageRun(id, outcome, message);
  } catch (...) {
  }
}

// The stage's own options: the JSON of every option less those every tool shares.
nlohmann::json StageOptions(const std::string& options_json) {
  nlohmann::json options = nlohmann::json::parse(options_json, nullptr, false);
  if (!options.is_object()) return nlohmann::json();
  for (const std::string& shared : CommonOptionNames()) options.erase(shared);
  return options;
}

}  // namespace

void RecordStageRun(Database& db, const RunInfo& run, const std::string& inputs_digest,
                    const std::function<std::string(StageRunId)>& work) {
  StageRunRow row;
  row.stage = run.stage;
  row.started_at = run.started_at;
  row.outcome = "running";
  row.options_json = run.options_json;
  row.inputs_digest = inputs_digest;
  row.benthic_version = kVersion;
  const StageRunId id = db.BeginStageRun(row);
  std::string message;
  try {
    message = work(id);
  } catch (const BadInput& e) {
    EndQuietly(db, id, "bad-input", e.what());
    throw;
  } catch (const std::exception& e) {
    EndQuietly(db, id, "failed", e.what());
    throw;
  } catch (...) {
    EndQuietly(db, id, "failed", "ended by an unknown error");
    throw;
  }
  db.EndStageRun(id, "success", message);
}

std::optional<StageRunRow> LastSuccessfulRun(const Database& db, const std::string& stage) {
  std::optional<StageRunRow> last;
  for (StageRunRow& row : db.ReadStageRuns()) {
    if (row.stage == stage && row.outcome == "success") last = std::move(row);
  }
  return last;
}

bool IsUpToDate(const StageRunRow& last, const std::string& options_json,
                const std::string& inputs_digest) {
  return last.outcome == "success" && SameWork(last, options_json, inputs_digest, {});
}

std::string WorkKey(const std::string& options_json, const std::string& inputs_digest,
                    const std::string& benthic_version, const std::vector<std::string>& ignored) {
  nlohmann::json options = StageOptions(options_json);
  for (const std::string& name : ignored) {
    if (options.is_object()) options.erase(name);
  }
  // nlohmann::json keeps object keys sorted: equal options give equal texts.
  return nlohmann::json{{"options", options},
                        {"inputs_digest", inputs_digest},
                        {"benthic_version", benthic_version}}
      .dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

bool SameWork(const StageRunRow& earlier, const std::string& options_json,
              const std::string& inputs_digest, const std::vector<std::string>& ignored) {
  return WorkKey(earlier.options_json, earlier.inputs_digest, earlier.benthic_version, ignored) ==
         WorkKey(options_json, inputs_digest, kVersion, ignored);
}

namespace {
std::string WorkMetaKey(const std::string& stage) { return "work." + stage; }
std::string InputsMetaKey(const std::string& stage) { return "work." + stage + ".inputs"; }
}  // namespace

bool KeepsWork(const Database& db, const std::string& stage, const std::string& options_json,
               const std::string& inputs_digest, const std::vector<std::string>& ignored) {
  return db.Meta(WorkMetaKey(stage)) == WorkKey(options_json, inputs_digest, kVersion, ignored);
}

void StoreWork(Database& db, const std::string& stage, const std::string& options_json,
               const std::string& inputs_digest, const std::vector<std::string>& ignored) {
  db.SetMeta(WorkMetaKey(stage), WorkKey(options_json, inputs_digest, kVersion, ignored));
  db.SetMeta(InputsMetaKey(stage), inputs_digest);
}

std::optional<std::string> StoredWorkKey(const Database& db, const std::string& stage) {
  return db.Meta(WorkMetaKey(stage));
}

std::optional<std::string> StoredWorkInputs(const Database& db, const std::string& stage) {
  return db.Meta(InputsMetaKey(stage));
}

std::string FeaturesDigest(const Database& db) {
  Digest digest;
  digest.Update(StoredWorkKey(db, "features").value_or(""));
  for (const auto& [id, rows] : db.ReadKeypointCounts()) {
    digest.Update(id.value);
    digest.Update(std::int64_t{rows});
  }
  return digest.Hex();
}

}  // namespace benthic
