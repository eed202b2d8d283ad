#include "benthic/core/database.h"

#include <sqlite3.h>

#include <cstring>
#include <filesystem>

#include "benthic/core/error.h"
#include "benthic/core/version.h"
#include "database_schema.h"
#include "sqlite_statement.h"

namespace benthic {
using internal::Statement;
namespace {

bool TableExists(sqlite3* db, const std::string& path, const std::string& table) {
  Statement s(db, "SELECT 1 FROM sqlite_master WHERE type='table' AND name=?", path);
  s.Bind(1, table);
  return s.Step();
}

sqlite3* OpenHandle(const std::string& path, int flags) {
  sqlite3* handle = nullptr;
  const int rc = sqlite3_open_v2(path.c_str(), &handle, flags, nullptr);
  if (rc != SQLITE_OK) {
    const std::string reason = handle ? sqlite3_errmsg(handle) : "out of memory";
    sqlite3_close(handle);
    const std::string message = path + ": cannot open the database: " + reason;
    if ((rc & 0xff) == SQLITE_CANTOPEN || (rc & 0xff) == SQLITE_PERM || rc == SQLITE_NOMEM) {
      throw EnvironmentError(message);
    }
    throw BadInput(message);
  }
  sqlite3_busy_timeout(handle, 10000);
  sqlite3_extended_result_codes(handle, 1);
  return handle;
}

}  // namespace

std::int64_t PairIdFromImageIds(ImageId a, ImageId b) {
  if (b < a) std::swap(a, b);
  return kMaxNumImages * a.value + b.value;
}

std::pair<ImageId, ImageId> ImageIdsFromPairId(std::int64_t pair_id) {
  return {ImageId(pair_id / kMaxNumImages), ImageId(pair_id % kMaxNumImages)};
}

Database::Database(sqlite3* handle, std::string path) : handle_(handle), path_(std::move(path)) {}

Database::Database(Database&& other) noexcept
    : handle_(std::exchange(other.handle_, nullptr)), path_(std::move(other.path_)) {}

Database& Database::operator=(Database&& other) noexcept {
  if (this != &other) {
    Close();
    handle_ = std::exchange(other.handle_, nullptr);
    path_ = std::move(other.path_);
  }
  return *this;
}

Database::~Database() { Close(); }

void Database::Close() {
  if (handle_ != nullptr) sqlite3_close_v2(handle_);
  handle_ = nullptr;
}

Database Database::Create(const std::string& path) {
  if (std::filesystem::exists(path)) throw BadInput(path + ": already exists");
  Database db(OpenHandle(path, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE), path);
  Transaction transaction(db);
  db.Execute(schema::kColmapTables);
  db.Execute(schema::kBenthicTablesV1);
  db.Execute(schema::kBenthicTablesV2);
  db.SetMeta("format_version", std::to_string(kDatabaseFormatVersion));
  transaction.Commit();
  return db;
}

namespace {
// Opens `path` and checks that it is a SQLite database with COLMAP's images table.
sqlite3* OpenExisting(const std::string& path, int flags) {
  if (!std::filesystem::is_regular_file(path)) {
    throw BadInput(path + ": no such database file");
  }
  sqlite3* handle = OpenHandle(path, flags);
  // A file that is not SQLite fails here, on the first read.
  sqlite3_stmt* stmt = nullptr;
  const int rc = sqlite3_prepare_v2(
      handle, "SELECT 1 FROM sqlite_master WHERE type='table' AND name='images'", -1, &stmt,
      nullptr);
  const bool readable = rc == SQLITE_OK;
  const bool has_images = readable && sqlite3_step(stmt) == SQLITE_ROW;
  sqlite3_finalize(stmt);
  if (!has_images) {
    sqlite3_close(handle);
    throw BadInput(path + (readable ? ": not a benthic or COLMAP database (no images table)"
                                    : ": not a SQLite database (or it is corrupt)"));
  }
  return handle;
}
}  // namespace

void Database::RollBackHotJournal(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path + "-journal", ec)) return;
  sqlite3* handle = nullptr;
  if (sqlite3_open_v2(path.c_str(), &handle, SQLITE_OPEN_READWRITE, nullptr) == SQLITE_OK) {
    // The first read of a database with a hot journal rolls the journal back.
    sqlite3_exec(handle, "SELECT count(*) FROM sqlite_master", nullptr, nullptr, nullptr);
  }
  sqlite3_close(handle);
}

int Database::PeekFormatVersion(const std::string& path) {
  return Database(OpenExisting(path, SQLITE_OPEN_READONLY), path).FormatVersion();
}

Database Database::Open(const std::string& path) {
  Database db(OpenExisting(path, SQLITE_OPEN_READWRITE), path);
  const int version = db.FormatVersion();
  if (version > kDatabaseFormatVersion) {
    throw BadInput(path + ": written by a newer benthic (project format version " +
                   std::to_string(version) + "; this benthic " + std::string(kVersion) +
                   " reads versions up to " + std::to_string(kDatabaseFormatVersion) +
                   "): upgrade benthic to open it");
  }
  if (version < kDatabaseFormatVersion) db.MigrateToCurrentVersion(version);
  return db;
}

// The one path from an older format to the current one; each step runs in the same transaction.
void Database::MigrateToCurrentVersion(int from_version) {
  Transaction transaction(*this);
  if (from_version < 1) {
    // A plain COLMAP database: add benthic's tables beside COLMAP's.
    Execute(schema::kColmapTables);
    Execute(schema::kBenthicTablesV1);
  }
  if (from_version < 2) Execute(schema::kBenthicTablesV2);  // derived images, image problems
  SetMeta("format_version", std::to_string(kDatabaseFormatVersion));
  transaction.Commit();
}

int Database::FormatVersion() const {
  if (!TableExists(handle_, path_, "benthic_meta")) return 0;
  const auto text = Meta("format_version");
  // benthic's tables without a version, or a version that is not a whole number from 1 (-1 and
  // 2.5 were migrated silently): not a project benthic wrote.
  if (!text) {
    throw BadInput(path_ + ": benthic_meta has no format_version: the database is damaged (or "
                   "not benthic's); make the project again with benthic-init");
  }
  std::size_t used = 0;
  int version = 0;
  try {
    version = std::stoi(*text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text->size() || version < 1) {
    throw BadInput(path_ + ": benthic_meta.format_version is '" + *text + "', not a version (a "
                   "whole number from 1): the database is damaged");
  }
  return version;
}

void Database::Execute(const std::string& sql) const {
  const int rc = sqlite3_exec(handle_, sql.c_str(), nullptr, nullptr, nullptr);
  if (rc != SQLITE_OK) internal::ThrowSqliteError(handle_, rc, path_, "SQLite");
}

Database::Transaction::Transaction(Database& db) : db_(&db) { db.Execute("BEGIN IMMEDIATE"); }

Database::Transaction::~Transaction() {
  if (!done_) {
    try {
      db_->Execute("ROLLBACK");
    } catch (...) {
    }
  }
}

void Database::Transaction::Commit() {
  db_->Execute("COMMIT");
  done_ = true;
}

void Database::SetMeta(const std::string& key, const std::string& value) {
  Statement s(handle_, "INSERT OR REPLACE INTO benthic_meta(key, value) VALUES(?, ?)", path_);
  s.Bind(1, key).Bind(2, value).Run();
}

std::optional<std::string> Database::Meta(const std::string& key) const {
  Statement s(handle_, "SELECT value FROM benthic_meta WHERE key = ?", path_);
  s.Bind(1, key);
  if (!s.Step()) return std::nullopt;
  return s.Text(0);
}

CameraId Database::AddCamera(const CameraRow& c) {
  Statement s(handle_,
              "INSERT INTO cameras(camera_id, model, width, height, params, prior_focal_length) "
              "VALUES(?, ?, ?, ?, ?, ?)",
              path_);
  s.BindId(1, c.camera_id).Bind(2, std::int64_t{c.model_id}).Bind(3, std::int64_t{c.width});
  s.Bind(4, std::int64_t{c.height});
  s.BindBlob(5, c.params.data(), c.params.size() * sizeof(double));
  s.Bind(6, std::int64_t{c.prior_focal_length}).Run();
  return CameraId(sqlite3_last_insert_rowid(handle_));
}

std::vector<CameraRow> Database::ReadCameras() const {
  Statement s(handle_,
              "SELECT camera_id, model, width, height, params, prior_focal_length FROM cameras "
              "ORDER BY camera_id",
              path_);
  std::vector<CameraRow> out;
  while (s.Step()) {
    CameraRow c;
    c.camera_id = CameraId(s.Int(0));
    c.model_id = static_cast<int>(s.Int(1));
    c.width = static_cast<int>(s.Int(2));
    c.height = static_cast<int>(s.Int(3));
    c.params = s.Blob<double>(4);
    c.prior_focal_length = s.Int(5) != 0;
    out.push_back(std::move(c));
  }
  return out;
}

ImageId Database::AddImage(const ImageRow& image) {
  Statement s(handle_, "INSERT INTO images(image_id, name, camera_id) VALUES(?, ?, ?)", path_);
  s.BindId(1, image.image_id).Bind(2, image.name).Bind(3, image.camera_id.value).Run();
  return ImageId(sqlite3_last_insert_rowid(handle_));
}

std::vector<ImageRow> Database::ReadImages() const {
  Statement s(handle_, "SELECT image_id, name, camera_id FROM images ORDER BY image_id", path_);
  std::vector<ImageRow> out;
  while (s.Step()) out.push_back({ImageId(s.Int(0)), s.Text(1), CameraId(s.Int(2))});
  return out;
}

RigId Database::AddRig(const RigRow& rig) {
  Statement s(handle_, "INSERT INTO rigs(rig_id, name, baseline_m) VALUES(?, ?, ?)", path_);
  s.BindId(1, rig.rig_id).Bind(2, rig.name).Bind(3, rig.baseline_m).Run();
  return RigId(sqlite3_last_insert_rowid(handle_));
}

void Database::AddRigCamera(const RigCameraRow& r) {
  Statement s(handle_,
              "INSERT INTO rig_cameras(rig_id, camera_id, role, sensor_from_rig_qw, "
              "sensor_from_rig_qx, sensor_from_rig_qy, sensor_from_rig_qz, sensor_from_rig_tx, "
              "sensor_from_rig_ty, sensor_from_rig_tz) VALUES(?, ?, ?, ?, ?, ?, ?, ?, ?, ?)",
              path_);
  s.Bind(1, r.rig_id.value).Bind(2, r.camera_id.value).Bind(3, r.role);
  for (int i = 0; i < 4; ++i) s.Bind(4 + i, r.sensor_from_rig_q[i]);
  for (int i = 0; i < 3; ++i) s.Bind(8 + i, r.sensor_from_rig_t[i]);
  s.Run();
}

std::vector<RigRow> Database::ReadRigs() const {
  Statement s(handle_, "SELECT rig_id, name, baseline_m FROM rigs ORDER BY rig_id", path_);
  std::vector<RigRow> out;
  while (s.Step()) out.push_back({RigId(s.Int(0)), s.Text(1), s.Real(2)});
  return out;
}

std::vector<RigCameraRow> Database::ReadRigCameras() const {
  Statement s(handle_,
              "SELECT rig_id, camera_id, role, sensor_from_rig_qw, sensor_from_rig_qx, "
              "sensor_from_rig_qy, sensor_from_rig_qz, sensor_from_rig_tx, sensor_from_rig_ty, "
              "sensor_from_rig_tz FROM rig_cameras ORDER BY rig_id, camera_id",
              path_);
  std::vector<RigCameraRow> out;
  while (s.Step()) {
    RigCameraRow r;
    r.rig_id = RigId(s.Int(0));
    r.camera_id = CameraId(s.Int(1));
    r.role = s.Text(2);
    for (int i = 0; i < 4; ++i) r.sensor_from_rig_q[i] = s.Real(3 + i);
    for (int i = 0; i < 3; ++i) r.sensor_from_rig_t[i] = s.Real(7 + i);
    out.push_back(r);
  }
  return out;
}

FrameId Database::AddFrame(const FrameRow& f) {
  Statement s(handle_,
              "INSERT INTO frames(frame_id, name, timestamp, rig_id, left_image_id, "
              "right_image_id) VALUES(?, ?, ?, ?, ?, ?)",
              path_);
  s.BindId(1, f.frame_id).Bind(2, f.name);
  if (f.timestamp) {
    s.Bind(3, *f.timestamp);
  } else {
    s.BindNull(3);
  }
  s.BindId(4, f.rig_id).Bind(5, f.left_image_id.value).BindId(6, f.right_image_id).Run();
  return FrameId(sqlite3_last_insert_rowid(handle_));
}

std::vector<FrameRow> Database::ReadFrames() const {
  Statement s(handle_,
              "SELECT frame_id, name, timestamp, rig_id, left_image_id, right_image_id FROM frames "
              "ORDER BY frame_id",
              path_);
  std::vector<FrameRow> out;
  while (s.Step()) {
    FrameRow f;
    f.frame_id = FrameId(s.Int(0));
    f.name = s.Text(1);
    if (!s.IsNull(2)) f.timestamp = s.Real(2);
    f.rig_id = s.IdAt<RigIdTag>(3);
    f.left_image_id = ImageId(s.Int(4));
    f.right_image_id = s.IdAt<ImageIdTag>(5);
    out.push_back(f);
  }
  return out;
}

StageRunId Database::BeginStageRun(const StageRunRow& r) {
  Statement s(handle_,
              "INSERT INTO stage_runs(stage, started_at, ended_at, outcome, options_json, "
              "inputs_digest, benthic_version, message) VALUES(?, ?, ?, ?, ?, ?, ?, ?)",
              path_);
  s.Bind(1, r.stage).Bind(2, r.started_at);
  if (r.ended_at.empty()) {
    s.BindNull(3);
  } else {
    s.Bind(3, r.ended_at);
  }
  s.Bind(4, r.outcome.empty() ? std::string("running") : r.outcome).Bind(5, r.options_json);
  s.Bind(6, r.inputs_digest).Bind(7, r.benthic_version).Bind(8, r.message).Run();
  return StageRunId(sqlite3_last_insert_rowid(handle_));
}

void Database::EndStageRun(StageRunId run_id, const std::string& outcome,
                           const std::string& message) {
  Statement s(handle_,
              "UPDATE stage_runs SET ended_at = strftime('%Y-%m-%dT%H:%M:%fZ', 'now'), "
              "outcome = ?, message = ? WHERE run_id = ?",
              path_);
  s.Bind(1, outcome).Bind(2, message).Bind(3, run_id.value).Run();
}

std::vector<StageRunRow> Database::ReadStageRuns() const {
  Statement s(handle_,
              "SELECT run_id, stage, started_at, ended_at, outcome, options_json, inputs_digest, "
              "benthic_version, message FROM stage_runs ORDER BY run_id",
              path_);
  std::vector<StageRunRow> out;
  while (s.Step()) {
    out.push_back({StageRunId(s.Int(0)), s.Text(1), s.Text(2), s.Text(3), s.Text(4), s.Text(5),
                   s.Text(6), s.Text(7), s.Text(8)});
  }
  return out;
}

void Database::SetImageVariant(const ImageVariantRow& row) {
  Statement s(handle_,
              "INSERT OR REPLACE INTO image_variants(image_id, variant, path, run_id) "
              "VALUES(?, ?, ?, ?)",
              path_);
  s.Bind(1, row.image_id.value).Bind(2, row.variant).Bind(3, row.path).Bind(4, row.run_id.value);
  s.Run();
}

std::vector<ImageVariantRow> Database::ReadImageVariants(const std::string& variant) const {
  Statement s(handle_,
              "SELECT image_id, variant, path, run_id FROM image_variants WHERE variant = ? "
              "ORDER BY image_id",
              path_);
  s.Bind(1, variant);
  std::vector<ImageVariantRow> out;
  while (s.Step()) out.push_back({ImageId(s.Int(0)), s.Text(1), s.Text(2), StageRunId(s.Int(3))});
  return out;
}

void Database::SetImageProblem(const ImageProblemRow& row) {
  Statement s(handle_,
              "INSERT OR REPLACE INTO image_problems(image_id, stage, message, run_id) "
              "VALUES(?, ?, ?, ?)",
              path_);
  s.Bind(1, row.image_id.value).Bind(2, row.stage).Bind(3, row.message).Bind(4, row.run_id.value);
  s.Run();
}

void Database::ClearImageProblems(const std::string& stage) {
  Statement s(handle_, "DELETE FROM image_problems WHERE stage = ?", path_);
  s.Bind(1, stage).Run();
}

std::vector<ImageProblemRow> Database::ReadImageProblems() const {
  Statement s(handle_,
              "SELECT image_id, stage, message, run_id FROM image_problems ORDER BY image_id, stage",
              path_);
  std::vector<ImageProblemRow> out;
  while (s.Step()) out.push_back({ImageId(s.Int(0)), s.Text(1), s.Text(2), StageRunId(s.Int(3))});
  return out;
}

std::int64_t Database::CountRows(const std::string& table) const {
  Statement s(handle_, "SELECT count(*) FROM \"" + table + "\"", path_);
  s.Step();
  return s.Int(0);
}

std::string Database::IntegrityCheck() const {
  Statement s(handle_, "PRAGMA integrity_check", path_);
  std::string out;
  while (s.Step()) out += (out.empty() ? "" : "; ") + s.Text(0);
  return out;
}

}  // namespace benthic
