#include "benthic/core/database.h"

#include <gtest/gtest.h>

#include <cmath>
#include <sqlite3.h>

#include <cstring>
#include <filesystem>
#include <functional>
#include <limits>
#include <string>
#include <tuple>
#include <vector>

#include "benthic/core/error.h"
#include "testing/testing.h"

namespace benthic {
namespace {

using testing::BadInputMessage;
using testing::ReadTextFile;
using testing::ScratchDir;
using testing::WriteTextFile;

// Direct SQLite access, independent of Database, to inspect and tamper with files.
class RawDb {
 public:
  explicit RawDb(const std::string& path) {
    if (sqlite3_open_v2(path.c_str(), &db_, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE, nullptr) !=
        SQLITE_OK) {
      ADD_FAILURE() << "cannot open " << path;
    }
  }
  ~RawDb() { sqlite3_close(db_); }
  void Exec(const std::string& sql) {
    char* error = nullptr;
    if (sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &error) != SQLITE_OK) {
      ADD_FAILURE() << sql << ": " << (error ? error : "?");
    }
    sqlite3_free(error);
  }
  // Every row of `sql` as text columns (NULL as "<null>").
  std::vector<std::vector<std::string>> Rows(const std::string& sql) {
    std::vector<std::vector<std::string>> rows;
    sqlite3_stmt* stmt = nullptr;
    if (sqlite3_prepare_v2(db_, sql.c_str(), -1, &stmt, nullptr) != SQLITE_OK) {
      ADD_FAILURE() << sql << ": " << sqlite3_errmsg(db_);
      return rows;
    }
    while (sqlite3_step(stmt) == SQLITE_ROW) {
      std::vector<std::string> row;
      for (int c = 0; c < sqlite3_column_count(stmt); ++c) {
        const auto* text = sqlite3_column_text(stmt, c);
        row.push_back(text ? reinterpret_cast<const char*>(text) : "<null>");
      }
      rows.push_back(row);
    }
    sqlite3_finalize(stmt);
    return rows;
  }
  std::vector<std::uint32_t> MatchesBlob(std::int64_t pair_id) {
    std::vector<std::uint32_t> out;
    sqlite3_stmt* stmt = nullptr;
    sqlite3_prepare_v2(db_, "SELECT data FROM matches WHERE pair_id = ?", -1, &stmt, nullptr);
    sqlite3_bind_int64(stmt, 1, pair_id);
    if (sqlite3_step(stmt) == SQLITE_ROW) {
      out.resize(sqlite3_column_bytes(stmt, 0) / sizeof(std::uint32_t));
      std::memcpy(out.data(), sqlite3_column_blob(stmt, 0), out.size() * sizeof(std::uint32_t));
    }
    sqlite3_finalize(stmt);
    return out;
  }
  bool HasTable(const std::string& name) {
    return !Rows("SELECT 1 FROM sqlite_master WHERE type='table' AND name='" + name + "'").empty();
  }

 private:
  sqlite3* db_ = nullptr;
};

// PRAGMA table_info rows without the column index: name, type, notnull, pk.
std::vector<std::vector<std::string>> Columns(const std::string& path, const std::string& table) {
  return RawDb(path).Rows("SELECT name, type, \"notnull\", pk FROM pragma_table_info('" + table +
                          "') ORDER BY cid");
}


bool Contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

CameraRow SampleCamera() {
  CameraRow c;
  c.model_id = 4;
  c.width = 640;
  c.height = 480;
  c.params = {512.25, 511.75, 320.5, 240.5, -0.1, 1.0 / 3.0, 1e-300, -2.5e-7};
  c.prior_focal_length = true;
  return c;
}

// COLMAP's reading of a keypoint's scale: the affine shape's mean column length, the scale
// column, or 1 for positions only.
TEST(Keypoints, ScaleFollowsTheLayout) {
  Keypoints affine;
  affine.rows = 2;
  affine.cols = 6;
  // scale 2 at 30 degrees (as benthic-features writes it), then a sheared shape: columns of
  // length 5 and 1.
  const float c = 2 * std::cos(M_PI / 6), s = 2 * std::sin(M_PI / 6);
  affine.data = {10, 20, c, -s, s, c, 1, 2, 3, 0, 4, 1};
  EXPECT_NEAR(affine.Scale(0), 2.0f, 1e-6);
  EXPECT_NEAR(affine.Scale(1), 3.0f, 1e-6);
  Keypoints four;
  four.rows = 1;
  four.cols = 4;
  four.data = {10, 20, 3.5f, 0.2f};
  EXPECT_EQ(four.Scale(0), 3.5f);
  Keypoints two;
  two.rows = 1;
  two.cols = 2;
  two.data = {10, 20};
  EXPECT_EQ(two.Scale(0), 1.0f);
}

TEST(PairId, ColmapFormula) {
  const std::int64_t expected = 3 * std::int64_t{2147483647} + 7;
  EXPECT_EQ(PairIdFromImageIds(ImageId(3), ImageId(7)), expected);
  EXPECT_EQ(PairIdFromImageIds(ImageId(7), ImageId(3)), expected);
  const auto [a, b] = ImageIdsFromPairId(expected);
  EXPECT_EQ(a, ImageId(3));
  EXPECT_EQ(b, ImageId(7));
  const auto [c, d] = ImageIdsFromPairId(PairIdFromImageIds(ImageId(2147483646), ImageId(1)));
  EXPECT_EQ(c, ImageId(1));
  EXPECT_EQ(d, ImageId(2147483646));
}

TEST(Database, CreateGivesCurrentVersionAndSoundFile) {
  ScratchDir dir;
  Database db = Database::Create(dir / "db.db");
  EXPECT_EQ(db.FormatVersion(), kDatabaseFormatVersion);
  EXPECT_EQ(db.Path(), dir / "db.db");
  EXPECT_EQ(db.IntegrityCheck(), "ok");
  EXPECT_EQ(db.CountRows("images"), 0);
  db.Close();
  EXPECT_EQ(Database::PeekFormatVersion(dir / "db.db"), kDatabaseFormatVersion);
}

TEST(Database, CreateOnExistingPathIsBadInput) {
  ScratchDir dir;
  WriteTextFile(dir / "db.db", "already here");
  const std::string message = BadInputMessage([&] { Database::Create(dir / "db.db"); });
  EXPECT_TRUE(Contains(message, dir / "db.db")) << message;
  EXPECT_EQ(ReadTextFile(dir / "db.db"), "already here");
}

TEST(Database, CamerasAndImagesRoundTrip) {
  ScratchDir dir;
  const CameraRow camera = SampleCamera();
  CameraRow pinhole;
  pinhole.model_id = 1;
  pinhole.width = 100;
  pinhole.height = 50;
  pinhole.params = {100, 100, 50, 25};
  {
    Database db = Database::Create(dir / "db.db");
    EXPECT_EQ(db.AddCamera(camera), CameraId(1));
    EXPECT_EQ(db.AddCamera(pinhole), CameraId(2));
    EXPECT_EQ(db.AddImage({ImageId(), "left/img 01.jpg", CameraId(1)}), ImageId(1));
    EXPECT_EQ(db.AddImage({ImageId(), "right/\xc3\xa9t\xc3\xa9.png", CameraId(2)}), ImageId(2));
  }
  Database db = Database::Open(dir / "db.db");
  const auto cameras = db.ReadCameras();
  ASSERT_EQ(cameras.size(), 2u);
  EXPECT_EQ(cameras[0].camera_id, CameraId(1));
  EXPECT_EQ(cameras[0].model_id, 4);
  EXPECT_EQ(cameras[0].width, 640);
  EXPECT_EQ(cameras[0].height, 480);
  EXPECT_EQ(cameras[0].params, camera.params);  // bit-exact doubles
  EXPECT_TRUE(cameras[0].prior_focal_length);
  EXPECT_EQ(cameras[1].model_id, 1);
  EXPECT_EQ(cameras[1].params, pinhole.params);
  EXPECT_FALSE(cameras[1].prior_focal_length);

  const auto images = db.ReadImages();
  ASSERT_EQ(images.size(), 2u);
  EXPECT_EQ(images[0].image_id, ImageId(1));
  EXPECT_EQ(images[0].name, "left/img 01.jpg");
  EXPECT_EQ(images[0].camera_id, CameraId(1));
  EXPECT_EQ(images[1].name, "right/\xc3\xa9t\xc3\xa9.png");
  EXPECT_EQ(images[1].camera_id, CameraId(2));
}

TEST(Database, ExplicitIdsAreKept) {
  ScratchDir dir;
  Database db = Database::Create(dir / "db.db");
  CameraRow camera = SampleCamera();
  camera.camera_id = CameraId(42);
  EXPECT_EQ(db.AddCamera(camera), CameraId(42));
  EXPECT_EQ(db.AddImage({ImageId(17), "a.jpg", CameraId(42)}), ImageId(17));
  EXPECT_EQ(db.ReadImages().at(0).image_id, ImageId(17));
}

TEST(Database, DuplicateImageNameIsInternalError) {
  ScratchDir dir;
  Database db = Database::Create(dir / "db.db");
  db.AddCamera(SampleCamera());
  db.AddImage({ImageId(), "a.jpg", CameraId(1)});
  EXPECT_THROW(db.AddImage({ImageId(), "a.jpg", CameraId(1)}), InternalError);
}

TEST(Database, RigsFramesRoundTrip) {
  ScratchDir dir;
  {
    Database db = Database::Create(dir / "db.db");
    const CameraId left = db.AddCamera(SampleCamera());
    const CameraId right = db.AddCamera(SampleCamera());
    const RigId rig = db.AddRig({RigId(), "rig0", 0.123456789});
    EXPECT_EQ(rig, RigId(1));
    db.AddRigCamera({rig, left, "left", {1, 0, 0, 0}, {0, 0, 0}});
    db.AddRigCamera({rig, right, "right", {0.5, 0.5, -0.5, 0.5}, {-0.12, 0.001, 0.0025}});
    const ImageId l = db.AddImage({ImageId(), "l07.jpg", left});
    const ImageId r = db.AddImage({ImageId(), "r07.jpg", right});
    const ImageId m = db.AddImage({ImageId(), "mono.jpg", left});
    EXPECT_EQ(db.AddFrame({FrameId(), "07", 12.5, rig, l, r}), FrameId(1));
    EXPECT_EQ(db.AddFrame({FrameId(), "mono", std::nullopt, RigId(), m, ImageId()}), FrameId(2));
  }
  Database db = Database::Open(dir / "db.db");
  const auto rigs = db.ReadRigs();
  ASSERT_EQ(rigs.size(), 1u);
  EXPECT_EQ(rigs[0].rig_id, RigId(1));
  EXPECT_EQ(rigs[0].name, "rig0");
  EXPECT_EQ(rigs[0].baseline_m, 0.123456789);

  const auto rig_cameras = db.ReadRigCameras();
  ASSERT_EQ(rig_cameras.size(), 2u);
  EXPECT_EQ(rig_cameras[0].camera_id, CameraId(1));
  EXPECT_EQ(rig_cameras[0].role, "left");
  EXPECT_EQ(rig_cameras[0].sensor_from_rig_q, (std::array<double, 4>{1, 0, 0, 0}));
  EXPECT_EQ(rig_cameras[1].rig_id, RigId(1));
  EXPECT_EQ(rig_cameras[1].camera_id, CameraId(2));
  EXPECT_EQ(rig_cameras[1].role, "right");
  EXPECT_EQ(rig_cameras[1].sensor_from_rig_q, (std::array<double, 4>{0.5, 0.5, -0.5, 0.5}));
  EXPECT_EQ(rig_cameras[1].sensor_from_rig_t, (std::array<double, 3>{-0.12, 0.001, 0.0025}));

  const auto frames = db.ReadFrames();
  ASSERT_EQ(frames.size(), 2u);
  EXPECT_EQ(frames[0].name, "07");
  ASSERT_TRUE(frames[0].timestamp.has_value());
  EXPECT_EQ(*frames[0].timestamp, 12.5);
  EXPECT_EQ(frames[0].rig_id, RigId(1));
  EXPECT_EQ(frames[0].left_image_id, ImageId(1));
  EXPECT_EQ(frames[0].right_image_id, ImageId(2));
  EXPECT_EQ(frames[1].frame_id, FrameId(2));
  EXPECT_EQ(frames[1].name, "mono");
  EXPECT_FALSE(frames[1].timestamp.has_value());
  EXPECT_FALSE(frames[1].rig_id.Valid());
  EXPECT_EQ(frames[1].left_image_id, ImageId(3));
  EXPECT_FALSE(frames[1].right_image_id.Valid());
  // NULL in the file, as COLMAP-side readers expect, not -1.
  EXPECT_EQ(
      RawDb(dir / "db.db").Rows("SELECT rig_id, right_image_id FROM frames WHERE frame_id = 2"),
      (std::vector<std::vector<std::string>>{{"<null>", "<null>"}}));
}

TEST(Database, StageRunBeginThenEnd) {
  ScratchDir dir;
  Database db = Database::Create(dir / "db.db");
  StageRunRow row;
  row.stage = "init";
  row.started_at = "2026-01-02T03:04:05.678Z";
  row.options_json = R"({"threads":2})";
  row.inputs_digest = "fnv1a64:0123456789abcdef";
  row.benthic_version = "0.1.0";
  const StageRunId id = db.BeginStageRun(row);
  auto runs = db.ReadStageRuns();
  ASSERT_EQ(runs.size(), 1u);
  EXPECT_EQ(runs[0].run_id, id);
  EXPECT_EQ(runs[0].stage, "init");
  EXPECT_EQ(runs[0].started_at, row.started_at);
  EXPECT_EQ(runs[0].outcome, "running");
  EXPECT_EQ(runs[0].ended_at, "");
  EXPECT_EQ(runs[0].options_json, row.options_json);
  EXPECT_EQ(runs[0].inputs_digest, row.inputs_digest);
  EXPECT_EQ(runs[0].benthic_version, "0.1.0");

  db.EndStageRun(id, "success", "3 images");
  runs = db.ReadStageRuns();
  ASSERT_EQ(runs.size(), 1u);
  EXPECT_EQ(runs[0].outcome, "success");
  EXPECT_EQ(runs[0].message, "3 images");
  ASSERT_EQ(runs[0].ended_at.size(), row.started_at.size()) << runs[0].ended_at;
  EXPECT_EQ(runs[0].ended_at.back(), 'Z');
  EXPECT_EQ(runs[0].ended_at[10], 'T');
  EXPECT_GT(runs[0].ended_at, row.started_at);
}

TEST(Database, MetaSetReplaceAndMissing) {
  ScratchDir dir;
  {
    Database db = Database::Create(dir / "db.db");
    EXPECT_FALSE(db.Meta("mode").has_value());
    db.SetMeta("mode", "mono");
    db.SetMeta("mode", "stereo");
    db.SetMeta("image_root", "/data/survey 1");
  }
  Database db = Database::Open(dir / "db.db");
  EXPECT_EQ(db.Meta("mode"), "stereo");
  EXPECT_EQ(db.Meta("image_root"), "/data/survey 1");
  EXPECT_EQ(db.Meta("format_version"), std::to_string(kDatabaseFormatVersion));
}

TEST(Database, TransactionRollsBackUnlessCommitted) {
  ScratchDir dir;
  Database db = Database::Create(dir / "db.db");
  {
    Database::Transaction t(db);
    db.AddCamera(SampleCamera());
  }
  EXPECT_EQ(db.CountRows("cameras"), 0);
  {
    Database::Transaction t(db);
    db.AddCamera(SampleCamera());
    t.Commit();
  }
  EXPECT_EQ(db.CountRows("cameras"), 1);
}

TEST(Database, KeypointsAndDescriptorsRoundTrip) {
  ScratchDir dir;
  Keypoints k;
  k.rows = 3;
  k.cols = 4;
  for (int i = 0; i < 12; ++i) k.data.push_back(static_cast<float>(i) * 1.5f - 3.25f);
  Descriptors d;
  d.rows = 2;
  d.cols = 128;
  for (int i = 0; i < 256; ++i) d.data.push_back(static_cast<std::uint8_t>(255 - i));
  {
    Database db = Database::Create(dir / "db.db");
    db.AddCamera(SampleCamera());
    db.AddImage({ImageId(), "a.jpg", CameraId(1)});
    db.WriteKeypoints(ImageId(1), k);
    db.WriteDescriptors(ImageId(1), d);
  }
  Database db = Database::Open(dir / "db.db");
  const auto k2 = db.ReadKeypoints(ImageId(1));
  ASSERT_TRUE(k2.has_value());
  EXPECT_EQ(k2->rows, 3);
  EXPECT_EQ(k2->cols, 4);
  EXPECT_EQ(k2->data, k.data);
  const auto d2 = db.ReadDescriptors(ImageId(1));
  ASSERT_TRUE(d2.has_value());
  EXPECT_EQ(d2->rows, 2);
  EXPECT_EQ(d2->cols, 128);
  EXPECT_EQ(d2->data, d.data);
  EXPECT_FALSE(db.ReadKeypoints(ImageId(2)).has_value());
  EXPECT_FALSE(db.ReadDescriptors(ImageId(2)).has_value());
}

// A full disk (here a file size limit) is the machine's refusal, not a bug: EnvironmentError
// naming the database; the transaction is rolled back and the database stays sound.
TEST(Database, FullDiskIsAnEnvironmentError) {
  ScratchDir dir;
  Database db = Database::Create(dir / "db.db");
  db.AddCamera(SampleCamera());
  db.AddImage({ImageId(), "a.jpg", CameraId(1)});
  Descriptors d;
  d.rows = 4000;
  d.cols = 128;
  d.data.assign(static_cast<std::size_t>(d.rows) * d.cols, 7);
  std::string message;
  {
    testing::FileSizeLimit limit(static_cast<long long>(std::filesystem::file_size(dir / "db.db")) + 8192);
    try {
      Database::Transaction transaction(db);
      db.WriteDescriptors(ImageId(1), d);
      transaction.Commit();
    } catch (const EnvironmentError& e) {
      message = e.what();
    }
  }
  EXPECT_NE(message.find(dir / "db.db"), std::string::npos) << message;
  EXPECT_FALSE(db.ReadDescriptors(ImageId(1)).has_value());
  EXPECT_EQ(db.IntegrityCheck(), "ok");
}

// A damaged file is bad input (restore it), not an internal error.
TEST(Database, DamagedFileIsBadInput) {
  ScratchDir dir;
  {
    Database db = Database::Create(dir / "db.db");
    Database::Transaction transaction(db);
    db.AddCamera(SampleCamera());
    for (int i = 0; i < 300; ++i) db.AddImage({ImageId(), "image_" + std::to_string(i), CameraId(1)});
    transaction.Commit();
  }
  // Page 4 is the images table's root (the schema on page 1 stays readable): its header
  // overwritten.
  std::string bytes = ReadTextFile(dir / "db.db");
  for (std::size_t i = 3 * 4096; i < 3 * 4096 + 64; ++i) bytes[i] = static_cast<char>(0x5a);
  WriteTextFile(dir / "db.db", bytes);
  const std::string message = BadInputMessage([&] {
    Database db = Database::Open(dir / "db.db");
    db.ReadImages();
  });
  EXPECT_NE(message.find("damaged"), std::string::npos) << message;
}

TEST(Database, BadKeypointShapeIsInternalError) {
  ScratchDir dir;
  Database db = Database::Create(dir / "db.db");
  Keypoints k;
  k.rows = 2;
  k.cols = 2;
  k.data = {1, 2, 3};
  EXPECT_THROW(db.WriteKeypoints(ImageId(1), k), InternalError);
}

TEST(Database, MatchesAreStoredSmallerIdFirst) {
  ScratchDir dir;
  const std::vector<std::pair<std::uint32_t, std::uint32_t>> b_to_a = {{1, 10}, {2, 20}, {5, 0}};
  {
    Database db = Database::Create(dir / "db.db");
    db.WriteMatches(ImageId(7), ImageId(3), b_to_a);  // b = 7 > a = 3
    db.WriteMatches(ImageId(1), ImageId(2), {{4, 40}});
  }
  const std::int64_t pair_id = 3 * std::int64_t{2147483647} + 7;
  EXPECT_EQ(RawDb(dir / "db.db").MatchesBlob(pair_id),
            (std::vector<std::uint32_t>{10, 1, 20, 2, 0, 5}));
  EXPECT_EQ(RawDb(dir / "db.db")
                .Rows("SELECT rows, cols FROM matches WHERE pair_id = " + std::to_string(pair_id)),
            (std::vector<std::vector<std::string>>{{"3", "2"}}));

  Database db = Database::Open(dir / "db.db");
  EXPECT_EQ(db.ReadMatches(ImageId(7), ImageId(3)), b_to_a);
  EXPECT_EQ(db.ReadMatches(ImageId(3), ImageId(7)),
            (std::vector<std::pair<std::uint32_t, std::uint32_t>>{{10, 1}, {20, 2}, {0, 5}}));
  EXPECT_EQ(db.ReadMatches(ImageId(1), ImageId(2)),
            (std::vector<std::pair<std::uint32_t, std::uint32_t>>{{4, 40}}));
  EXPECT_EQ(db.ReadMatches(ImageId(2), ImageId(1)),
            (std::vector<std::pair<std::uint32_t, std::uint32_t>>{{40, 4}}));
  EXPECT_TRUE(db.ReadMatches(ImageId(1), ImageId(3)).empty());
}

TEST(Database, EmptyMatchesRoundTrip) {
  ScratchDir dir;
  Database db = Database::Create(dir / "db.db");
  db.WriteMatches(ImageId(1), ImageId(2), {});
  EXPECT_EQ(db.CountRows("matches"), 1);
  EXPECT_TRUE(db.ReadMatches(ImageId(1), ImageId(2)).empty());
}

TEST(Database, TwoViewGeometryIsStoredInColmapOrder) {
  ScratchDir dir;
  // Image 7 -> image 3: x3^T F x7 = 0, pose 3_from_7 (a rotation about z and a translation).
  TwoViewGeometryRow g;
  g.config = TwoViewConfig::kCalibrated;
  g.inliers = {{1, 10}, {2, 20}};
  g.F = {1, 2, 3, 4, 5, 6, 7, 8, 10};
  g.E = {0, -3, 2, 3, 0, -1, -2, 1, 0};
  g.H = {2, 0, 0, 0, 4, 0, 0, 0, 1};
  const double h = std::sqrt(0.5);
  g.qvec = {h, 0, 0, h};  // 90 degrees about z
  g.tvec = {1, 2, 3};
  {
    Database db = Database::Create(dir / "db.db");
    db.WriteTwoViewGeometry(ImageId(7), ImageId(3), g);
  }
  Database db = Database::Open(dir / "db.db");
  EXPECT_EQ(db.ReadTwoViewGeometryPairIds(),
            (std::vector<std::int64_t>{3 * std::int64_t{2147483647} + 7}));
  // Read as stored (3 -> 7): transposed matrices, inverted homography and pose.
  const auto stored = db.ReadTwoViewGeometry(ImageId(3), ImageId(7));
  ASSERT_TRUE(stored.has_value());
  EXPECT_EQ(stored->config, TwoViewConfig::kCalibrated);
  EXPECT_EQ(stored->inliers, (FeatureMatches{{10, 1}, {20, 2}}));
  EXPECT_EQ(stored->F, (std::array<double, 9>{1, 4, 7, 2, 5, 8, 3, 6, 10}));
  EXPECT_EQ(stored->E, (std::array<double, 9>{0, 3, -2, -3, 0, 1, 2, -1, 0}));
  EXPECT_NEAR(stored->H[0], 0.5, 1e-15);
  EXPECT_NEAR(stored->H[4], 0.25, 1e-15);
  EXPECT_NEAR(stored->qvec[0], h, 1e-15);
  EXPECT_NEAR(stored->qvec[3], -h, 1e-15);
  // 7_from_3 = (R^T, -R^T t) with R = 90 degrees about z: R^T (1, 2, 3) = (2, -1, 3).
  EXPECT_NEAR(stored->tvec[0], -2, 1e-12);
  EXPECT_NEAR(stored->tvec[1], 1, 1e-12);
  EXPECT_NEAR(stored->tvec[2], -3, 1e-12);
  // Read the way it was written: the same values back.
  const auto back = db.ReadTwoViewGeometry(ImageId(7), ImageId(3));
  ASSERT_TRUE(back.has_value());
  EXPECT_EQ(back->inliers, g.inliers);
  EXPECT_EQ(back->F, g.F);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(back->tvec[i], g.tvec[i], 1e-12);
  EXPECT_FALSE(db.ReadTwoViewGeometry(ImageId(1), ImageId(2)).has_value());
}

TEST(Database, OpenMissingFileNamesIt) {
  ScratchDir dir;
  const std::string path = dir / "absent.db";
  const std::string message = BadInputMessage([&] { Database::Open(path); });
  EXPECT_TRUE(Contains(message, path)) << message;
  EXPECT_FALSE(std::filesystem::exists(path));
}

TEST(Database, OpenTextFileNamesIt) {
  ScratchDir dir;
  const std::string path = dir / "notes.db";
  const std::string text = "this is not a database, it is a text file long enough\n";
  WriteTextFile(path, text);
  const std::string message = BadInputMessage([&] { Database::Open(path); });
  EXPECT_TRUE(Contains(message, path)) << message;
  EXPECT_EQ(ReadTextFile(path), text);
}

TEST(Database, OpenSqliteWithoutImagesTableNamesIt) {
  ScratchDir dir;
  const std::string path = dir / "other.db";
  RawDb(path).Exec("CREATE TABLE something(x INTEGER)");
  const std::string message = BadInputMessage([&] { Database::Open(path); });
  EXPECT_TRUE(Contains(message, path)) << message;
  EXPECT_TRUE(Contains(message, "images")) << message;
}

TEST(Database, NewerVersionIsRefusedAndPeekChangesNothing) {
  ScratchDir dir;
  const std::string path = dir / "db.db";
  Database::Create(path).Close();
  RawDb(path).Exec("UPDATE benthic_meta SET value = '" +
                   std::to_string(kDatabaseFormatVersion + 1) + "' WHERE key = 'format_version'");
  const std::string before = ReadTextFile(path);

  const std::string message = BadInputMessage([&] { Database::Open(path); });
  EXPECT_TRUE(Contains(message, "newer")) << message;
  EXPECT_TRUE(Contains(message, path)) << message;
  EXPECT_EQ(Database::PeekFormatVersion(path), kDatabaseFormatVersion + 1);
  EXPECT_EQ(ReadTextFile(path), before);
  EXPECT_EQ(RawDb(path).Rows("SELECT value FROM benthic_meta WHERE key = 'format_version'"),
            (std::vector<std::vector<std::string>>{{std::to_string(kDatabaseFormatVersion + 1)}}));
}

TEST(Database, NonNumericFormatVersionIsBadInput) {
  ScratchDir dir;
  const std::string path = dir / "db.db";
  Database::Create(path).Close();
  RawDb(path).Exec("UPDATE benthic_meta SET value = 'one' WHERE key = 'format_version'");
  const std::string message = BadInputMessage([&] { Database::Open(path); });
  EXPECT_TRUE(Contains(message, "format_version")) << message;
  // -1 and 2.5 were migrated silently, a missing version too.
  for (const char* value : {"-1", "2.5", "0", ""}) {
    RawDb(path).Exec(std::string("UPDATE benthic_meta SET value = '") + value +
                     "' WHERE key = 'format_version'");
    const std::string bad = BadInputMessage([&] { Database::Open(path); });
    EXPECT_TRUE(Contains(bad, "format_version")) << value << ": " << bad;
  }
  RawDb(path).Exec("DELETE FROM benthic_meta WHERE key = 'format_version'");
  EXPECT_TRUE(Contains(BadInputMessage([&] { Database::Open(path); }), "no format_version"));
}

// --- COLMAP compatibility -------------------------------------------------------------------

class ColmapDatabase : public ::testing::Test {
 protected:
  void SetUp() override {
    if (testing::Colmap().empty()) GTEST_SKIP() << "colmap is not installed: skipping";
    colmap_path_ = dir_ / "colmap.db";
    const auto result =
        testing::RunCommand(testing::Quote(testing::Colmap()) +
                            " database_creator --database_path " + testing::Quote(colmap_path_));
    ASSERT_EQ(result.exit_code, 0) << result.out << result.err;
    ASSERT_TRUE(std::filesystem::exists(colmap_path_));
  }
  ScratchDir dir_;
  std::string colmap_path_;
};

TEST_F(ColmapDatabase, TablesMatchColumnForColumn) {
  const std::string ours = dir_ / "benthic.db";
  Database::Create(ours).Close();
  for (const char* table :
       {"cameras", "images", "keypoints", "descriptors", "matches", "two_view_geometries"}) {
    const auto theirs = Columns(colmap_path_, table);
    EXPECT_FALSE(theirs.empty()) << table;
    EXPECT_EQ(Columns(ours, table), theirs) << table;
  }
  const std::string index_query =
      "SELECT tbl_name FROM sqlite_master WHERE type = 'index' AND name = 'index_name'";
  EXPECT_EQ(RawDb(colmap_path_).Rows(index_query),
            (std::vector<std::vector<std::string>>{{"images"}}));
  EXPECT_EQ(RawDb(ours).Rows(index_query), RawDb(colmap_path_).Rows(index_query));
  const std::string index_columns = "SELECT name FROM pragma_index_info('index_name')";
  EXPECT_EQ(RawDb(ours).Rows(index_columns), RawDb(colmap_path_).Rows(index_columns));
}

TEST(Database, OpenMigratesVersionOneToTheCurrentVersion) {
  ScratchDir dir;
  const std::string path = dir / "v1.db";
  {
    Database db = Database::Create(path);
    db.AddCamera({CameraId(), 4, 64, 48, {1, 1, 32, 24, 0, 0, 0, 0}, true});
  }
  // What a version 1 database looked like: no image_variants, no image_problems.
  RawDb(path).Exec(
      "DROP TABLE image_variants; DROP TABLE image_problems; "
      "UPDATE benthic_meta SET value = '1' WHERE key = 'format_version'");
  EXPECT_EQ(Database::PeekFormatVersion(path), 1);
  Database db = Database::Open(path);
  EXPECT_EQ(db.FormatVersion(), kDatabaseFormatVersion);
  EXPECT_EQ(db.ReadCameras().size(), 1u);  // the data survives the migration
  db.SetImageVariant({ImageId(1), "colour", "images/colour/a.png", StageRunId(3)});
  db.SetImageVariant({ImageId(1), "colour", "images/colour/b.png", StageRunId(4)});  // replaces
  const auto variants = db.ReadImageVariants("colour");
  ASSERT_EQ(variants.size(), 1u);
  EXPECT_EQ(variants[0].path, "images/colour/b.png");
  EXPECT_EQ(variants[0].run_id, StageRunId(4));
  EXPECT_TRUE(db.ReadImageVariants("other").empty());
  db.SetImageProblem({ImageId(2), "colour", "truncated", StageRunId(4)});
  db.SetImageProblem({ImageId(3), "features", "too dark", StageRunId(5)});
  ASSERT_EQ(db.ReadImageProblems().size(), 2u);
  db.ClearImageProblems("colour");
  const auto problems = db.ReadImageProblems();
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems[0].message, "too dark");
}

TEST_F(ColmapDatabase, OpenMigratesAColmapDatabase) {
  EXPECT_EQ(Database::PeekFormatVersion(colmap_path_), 0);
  {
    Database db = Database::Open(colmap_path_);
    EXPECT_EQ(db.FormatVersion(), kDatabaseFormatVersion);
    EXPECT_EQ(db.AddCamera(SampleCamera()), CameraId(1));
  }
  RawDb raw(colmap_path_);
  for (const char* table : {"benthic_meta", "rigs", "rig_cameras", "frames", "stage_runs"}) {
    EXPECT_TRUE(raw.HasTable(table)) << table;
  }
  EXPECT_EQ(Database::PeekFormatVersion(colmap_path_), kDatabaseFormatVersion);
  Database db = Database::Open(colmap_path_);
  const auto cameras = db.ReadCameras();
  ASSERT_EQ(cameras.size(), 1u);
  EXPECT_EQ(cameras[0].params, SampleCamera().params);
  EXPECT_EQ(db.IntegrityCheck(), "ok");
}

}  // namespace
}  // namespace benthic
