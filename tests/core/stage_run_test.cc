// One stage run's record: success with the work's message, bad-input and failed with the
// error, the exception passed on; and the up-to-date question.
#include "benthic/core/stage_run.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include "benthic/core/tool.h"
#include "benthic/core/version.h"
#include "testing/testing.h"

namespace benthic {
namespace {

using testing::ScratchDir;

RunInfo RunOf(const std::string& options_json) {
  return {"sfm", "2026-12-17T10:00:00Z", options_json};
}

TEST(StageRun, RecordsSuccessWithTheWorksMessageAndRunId) {
  ScratchDir dir;
  Database db = Database::Create(dir / "database.db");
  StageRunId seen;
  RecordStageRun(db, RunOf(R"({"max-error":4})"), "fnv1a64:1", [&](StageRunId id) {
    seen = id;
    EXPECT_EQ(db.ReadStageRuns().back().outcome, "running");
    return std::string("12 images");
  });
  const StageRunRow row = db.ReadStageRuns().back();
  EXPECT_EQ(row.run_id, seen);
  EXPECT_EQ(row.stage, "sfm");
  EXPECT_EQ(row.started_at, "2026-12-17T10:00:00Z");
  EXPECT_EQ(row.options_json, R"({"max-error":4})");
  EXPECT_EQ(row.outcome, "success");
  EXPECT_EQ(row.message, "12 images");
  EXPECT_EQ(row.inputs_digest, "fnv1a64:1");
  EXPECT_EQ(row.benthic_version, kVersion);
  EXPECT_FALSE(row.ended_at.empty());
}

TEST(StageRun, BadInputWhileWorkingIsRecordedAsBadInputAndPassedOn) {
  ScratchDir dir;
  Database db = Database::Create(dir / "database.db");
  EXPECT_THROW(RecordStageRun(db, RunOf("{}"), "d",
                              [](StageRunId) -> std::string { throw BadInput("x.png: corrupt"); }),
               BadInput);
  EXPECT_EQ(db.ReadStageRuns().back().outcome, "bad-input");
  EXPECT_EQ(db.ReadStageRuns().back().message, "x.png: corrupt");
  EXPECT_THROW(RecordStageRun(db, RunOf("{}"), "d",
                              [](StageRunId) -> std::string { throw std::runtime_error("disk"); }),
               std::runtime_error);
  EXPECT_EQ(db.ReadStageRuns().back().outcome, "failed");
  EXPECT_EQ(db.ReadStageRuns().back().message, "disk");
}

TEST(StageRun, UpToDateOnlyWithTheSameStageOptionsInputsAndVersion) {
  ScratchDir dir;
  Database db = Database::Create(dir / "database.db");
  EXPECT_FALSE(LastSuccessfulRun(db, "sfm").has_value());
  const std::string options = R"({"max-error":4,"threads":2,"progress":"none","project":"p"})";
  RecordStageRun(db, RunOf(options), "d1", [](StageRunId) { return std::string("first"); });
  EXPECT_THROW(RecordStageRun(db, RunOf(options), "d2",
                              [](StageRunId) -> std::string { throw BadInput("later, bad"); }),
               BadInput);
  const auto last = LastSuccessfulRun(db, "sfm");
  ASSERT_TRUE(last.has_value());
  EXPECT_EQ(last->message, "first");  // the failed run after it does not count
  EXPECT_FALSE(LastSuccessfulRun(db, "mvs").has_value());

  EXPECT_TRUE(IsUpToDate(*last, options, "d1"));
  // The options every tool shares do not change a result...
  EXPECT_TRUE(IsUpToDate(*last, R"({"max-error":4,"threads":1,"progress":"bar","project":"q"})", "d1"));
  // ...a stage option, the inputs and the version do.
  EXPECT_FALSE(IsUpToDate(*last, R"({"max-error":2,"threads":2})", "d1"));
  EXPECT_FALSE(IsUpToDate(*last, options, "d2"));
  StageRunRow older = *last;
  older.benthic_version = "0.0.1";
  EXPECT_FALSE(IsUpToDate(older, options, "d1"));
}

TEST(StageRun, SameWorkIgnoresTheNamedOptionsAndTheOutcome) {
  StageRunRow killed;
  killed.outcome = "running";  // a killed run: its finished items still count
  killed.options_json = R"({"image-range":"0:4","window":5,"threads":2})";
  killed.inputs_digest = "d1";
  killed.benthic_version = kVersion;
  EXPECT_TRUE(SameWork(killed, R"({"image-range":"4:8","window":5})", "d1", {"image-range"}));
  EXPECT_FALSE(SameWork(killed, R"({"image-range":"4:8","window":5})", "d1", {}));
  EXPECT_FALSE(SameWork(killed, R"({"image-range":"0:4","window":7})", "d1", {"image-range"}));
  EXPECT_FALSE(SameWork(killed, R"({"image-range":"0:4","window":5})", "d2", {"image-range"}));
  EXPECT_FALSE(IsUpToDate(killed, R"({"image-range":"0:4","window":5})", "d1"));
}

// A stage's results in the project are kept only for a run with the key that made them.
TEST(StageRun, KeepsWorkOnlyForTheKeyStoredWithTheResults) {
  ScratchDir dir;
  Database db = Database::Create(dir / "database.db");
  const std::string options = R"({"pairs":"sequential","ratio":0.8,"threads":2})";
  EXPECT_FALSE(KeepsWork(db, "match", options, "d1", {"pairs"}));  // nothing stored: none kept
  EXPECT_FALSE(StoredWorkInputs(db, "match").has_value());
  StoreWork(db, "match", options, "d1", {"pairs"});
  EXPECT_TRUE(KeepsWork(db, "match", options, "d1", {"pairs"}));
  EXPECT_TRUE(KeepsWork(db, "match", R"({"pairs":"exhaustive","ratio":0.8,"threads":1})", "d1",
                        {"pairs"}));
  EXPECT_FALSE(KeepsWork(db, "match", R"({"pairs":"sequential","ratio":0.7})", "d1", {"pairs"}));
  EXPECT_FALSE(KeepsWork(db, "match", options, "d2", {"pairs"}));
  EXPECT_FALSE(KeepsWork(db, "features", options, "d1", {"pairs"}));
  EXPECT_EQ(StoredWorkInputs(db, "match"), "d1");
  EXPECT_EQ(StoredWorkKey(db, "match"), WorkKey(options, "d1", kVersion, {"pairs"}));
  EXPECT_NE(WorkKey(options, "d1", kVersion, {}), WorkKey(options, "d1", "0.0.1", {}));
}

// The features digest changes with the features run that made them and with any image's count.
TEST(StageRun, FeaturesDigestFollowsTheFeaturesRunAndTheCounts) {
  ScratchDir dir;
  Database db = Database::Create(dir / "database.db");
  db.AddCamera({CameraId(), 1, 10, 10, {5, 5, 5, 5}, false});
  db.AddImage({ImageId(), "a.png", CameraId(1)});
  Keypoints k;
  k.rows = 1;
  k.cols = 2;
  k.data = {1, 2};
  db.WriteKeypoints(ImageId(1), k);
  const std::string first = FeaturesDigest(db);
  StoreWork(db, "features", R"({"max-features":100})", "d1", {});
  const std::string stored = FeaturesDigest(db);
  EXPECT_NE(stored, first);
  StoreWork(db, "features", R"({"max-features":50})", "d1", {});
  EXPECT_NE(FeaturesDigest(db), stored);
  k.rows = 0;
  k.data.clear();
  const std::string fifty = FeaturesDigest(db);
  db.WriteKeypoints(ImageId(1), k);
  EXPECT_NE(FeaturesDigest(db), fifty);
}

}  // namespace
}  // namespace benthic
