#pragma once
// The project database (database.db, SQLite): the single source of truth of a benthic project.
//
// COLMAP 3.8 tables, column for column (so the `colmap` program reads and extends our projects
// and we read its databases):
//   cameras(camera_id, model, width, height, params BLOB, prior_focal_length)
//       params: float64 array in the model's order, e.g. OPENCV (model 4): fx fy cx cy k1 k2 p1 p2;
//       principal point in COLMAP's convention (centre of the top-left pixel at 0.5, 0.5).
//   images(image_id, name UNIQUE, camera_id, prior_qw..prior_tz)
//       name: path relative to the project's image root, '/'-separated.
//   keypoints(image_id, rows, cols, data)     data: float32 rows x cols (cols 2, 4 or 6)
//   descriptors(image_id, rows, cols, data)   data: uint8 rows x 128
//   matches(pair_id, rows, cols, data)        data: uint32 rows x 2 (image_id1's, image_id2's)
//   two_view_geometries(pair_id, rows, cols, data, config, F, E, H, qvec, tvec)
//       pair_id = 2147483647 * min(id1, id2) + max(id1, id2); matrices are float64 row-major.
//
// benthic's own tables (COLMAP ignores them):
//   benthic_meta(key PRIMARY KEY, value)      format_version, mode (stereo|mono), image_root,
//       work.<stage> and work.<stage>.inputs: what made a stage's results (core/stage_run.h)
//   rigs(rig_id, name, baseline_m)            one rig per stereo camera
//   rig_cameras(rig_id, camera_id, role, sensor_from_rig_qw..qz, sensor_from_rig_tx..tz)
//       role "left" (the rig frame: identity) or "right" (OpenCV's R, T: right_from_left)
//   frames(frame_id, name, timestamp, rig_id, left_image_id, right_image_id)
//       one row per stereo pair; a mono project has one row per image with rig_id and
//       right_image_id NULL. `name` is the pairing key (e.g. "07" for left07/right07).
//   stage_runs(run_id, stage, started_at, ended_at, outcome, options_json, inputs_digest,
//              benthic_version, message)
//       outcome: running (a run that was killed stays so), success, failed, bad-input.
//   image_variants(image_id, variant, path, run_id)                          (since version 2)
//       derived copies of an image that later stages read instead of the original, e.g.
//       variant "colour" (benthic-colour); path relative to the project folder
//   image_problems(image_id, stage, message, run_id)                         (since version 2)
//       images a stage could not use (e.g. benthic-colour --skip-bad), with the reason
//
// Format versions: 0 is a plain COLMAP database (no benthic_meta); 1 added benthic's tables;
// 2 (the current one) added image_variants and image_problems.
// Database::Open migrates older versions through MigrateToCurrentVersion() and refuses a newer
// version with BadInput.
#include <array>
#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "benthic/core/ids.h"

struct sqlite3;

namespace benthic {

inline constexpr int kDatabaseFormatVersion = 2;
inline constexpr std::int64_t kMaxNumImages = 2147483647;  // COLMAP's pair_id factor

// COLMAP's rule: the smaller image id first.
std::int64_t PairIdFromImageIds(ImageId a, ImageId b);
std::pair<ImageId, ImageId> ImageIdsFromPairId(std::int64_t pair_id);

struct CameraRow {
  CameraId camera_id;          // assigned by AddCamera
  int model_id = 0;            // COLMAP camera model id (PINHOLE = 1, OPENCV = 4, ...)
  int width = 0;
  int height = 0;
  std::vector<double> params;  // in the model's order, COLMAP's pixel convention
  bool prior_focal_length = false;
};

struct ImageRow {
  ImageId image_id;  // assigned by AddImage
  std::string name;  // relative to the image root, '/'-separated
  CameraId camera_id;
};

struct RigRow {
  RigId rig_id;
  std::string name;
  double baseline_m = 0;  // distance between the two camera centres, metres
};

struct RigCameraRow {
  RigId rig_id;
  CameraId camera_id;
  std::string role;                                     // "left" or "right"
  std::array<double, 4> sensor_from_rig_q{1, 0, 0, 0};  // unit quaternion w, x, y, z
  std::array<double, 3> sensor_from_rig_t{0, 0, 0};     // metres
};

struct FrameRow {
  FrameId frame_id;
  std::string name;                 // the pairing key
  std::optional<double> timestamp;  // seconds, when known
  RigId rig_id;                     // invalid in mono projects
  ImageId left_image_id;            // the single image in mono projects
  ImageId right_image_id;           // invalid in mono projects
};

struct StageRunRow {
  StageRunId run_id;
  std::string stage;
  std::string started_at;  // ISO 8601 UTC
  std::string ended_at;    // empty while running
  std::string outcome;     // running, success, failed, bad-input
  std::string options_json;
  std::string inputs_digest;
  std::string benthic_version;
  std::string message;
};

struct ImageVariantRow {
  ImageId image_id;
  std::string variant;  // "colour"
  std::string path;     // relative to the project folder
  StageRunId run_id;    // the run that wrote it
};

struct ImageProblemRow {
  ImageId image_id;
  std::string stage;    // the stage that could not use the image
  std::string message;  // why
  StageRunId run_id;
};

struct FeatureMatrix {  // rows x cols, row-major
  int rows = 0;
  int cols = 0;
};
struct Keypoints : FeatureMatrix {
  std::vector<float> data;
  // Keypoint i's scale in pixels as COLMAP reads it: the mean length of its affine shape's two
  // columns (6 columns: x y a11 a12 a21 a22), the scale column (4: x y scale orientation), or 1
  // when only positions are held.
  float Scale(int i) const {
    const float* k = &data[static_cast<std::size_t>(i) * cols];
    if (cols == 6) return 0.5f * (std::hypot(k[2], k[4]) + std::hypot(k[3], k[5]));
    if (cols == 4) return k[2];
    return 1.0f;
  }
};
struct Descriptors : FeatureMatrix {
  std::vector<std::uint8_t> data;
};

using FeatureMatches = std::vector<std::pair<std::uint32_t, std::uint32_t>>;

// COLMAP 3.8's TwoViewGeometry::ConfigurationType values (two_view_geometries.config).
enum class TwoViewConfig : int {
  kUndefined = 0,
  kDegenerate = 1,
  kCalibrated = 2,    // E (and F) hold; the relative pose is known
  kUncalibrated = 3,  // only F
  kPlanar = 4,
  kPanoramic = 5,
  kPlanarOrPanoramic = 6,
  kWatermark = 7,
  kMultiple = 8,
};

// The verified geometry of an image pair, stated for (a, b) as passed to WriteTwoViewGeometry:
// x_b^T F x_a = 0 (pixels, COLMAP convention), y_b^T E y_a = 0 (normalised rays), and the pose
// b_from_a (unit-length translation when its scale is unknown). Stored in COLMAP's order (the
// smaller id first, matrices transposed and the pose inverted when b < a), row-major float64.
struct TwoViewGeometryRow {
  TwoViewConfig config = TwoViewConfig::kUndefined;
  FeatureMatches inliers;  // (index in a's keypoints, index in b's)
  std::array<double, 9> F{};
  std::array<double, 9> E{};
  std::array<double, 9> H{};
  std::array<double, 4> qvec{1, 0, 0, 0};  // b_from_a rotation, w x y z
  std::array<double, 3> tvec{0, 0, 0};     // b_from_a translation
};

class Database {
 public:
  // Creates a new database file with every table (the file must not exist).
  static Database Create(const std::string& path);
  // Opens an existing database; migrates an older format, refuses a newer one (BadInput).
  static Database Open(const std::string& path);
  // The format version of a database file, read without changing it (0: plain COLMAP).
  static int PeekFormatVersion(const std::string& path);
  // When a killed writer left `path`-journal (a hot journal), rolls it back into `path` now, so
  // that it can never be replayed into another file renamed over `path`. Best effort: a file
  // that SQLite cannot open is left as it is.
  static void RollBackHotJournal(const std::string& path);

  Database(Database&& other) noexcept;
  Database& operator=(Database&& other) noexcept;
  ~Database();

  // RAII transaction: rolled back unless Commit() is called.
  class Transaction {
   public:
    explicit Transaction(Database& db);
    ~Transaction();
    void Commit();

   private:
    Database* db_;
    bool done_ = false;
  };

  const std::string& Path() const { return path_; }
  int FormatVersion() const;
  void Close();

  void SetMeta(const std::string& key, const std::string& value);
  std::optional<std::string> Meta(const std::string& key) const;

  CameraId AddCamera(const CameraRow& camera);
  std::vector<CameraRow> ReadCameras() const;
  ImageId AddImage(const ImageRow& image);
  std::vector<ImageRow> ReadImages() const;
  RigId AddRig(const RigRow& rig);
  void AddRigCamera(const RigCameraRow& row);
  std::vector<RigRow> ReadRigs() const;
  std::vector<RigCameraRow> ReadRigCameras() const;
  FrameId AddFrame(const FrameRow& frame);
  std::vector<FrameRow> ReadFrames() const;

  void WriteKeypoints(ImageId image_id, const Keypoints& keypoints);
  std::optional<Keypoints> ReadKeypoints(ImageId image_id) const;
  void WriteDescriptors(ImageId image_id, const Descriptors& descriptors);
  std::optional<Descriptors> ReadDescriptors(ImageId image_id) const;
  // Matches as (index in a's keypoints, index in b's); stored in COLMAP's order (smaller id first).
  void WriteMatches(ImageId a, ImageId b, const FeatureMatches& matches);
  FeatureMatches ReadMatches(ImageId a, ImageId b) const;
  void WriteTwoViewGeometry(ImageId a, ImageId b, const TwoViewGeometryRow& geometry);
  std::optional<TwoViewGeometryRow> ReadTwoViewGeometry(ImageId a, ImageId b) const;
  // The images that have a keypoints row, and the pairs that have a two_view_geometries row.
  std::vector<ImageId> ReadKeypointImageIds() const;
  // Each keypoints row's image and number of keypoints, without reading the blobs.
  std::vector<std::pair<ImageId, int>> ReadKeypointCounts() const;
  std::vector<std::int64_t> ReadTwoViewGeometryPairIds() const;
  // Deletes every matches and two_view_geometries row; ClearFeatures also every keypoints and
  // descriptors row (and so the matches made from them).
  void ClearMatches();
  void ClearFeatures();

  void SetImageVariant(const ImageVariantRow& row);
  std::vector<ImageVariantRow> ReadImageVariants(const std::string& variant) const;
  void SetImageProblem(const ImageProblemRow& row);
  void ClearImageProblems(const std::string& stage);
  std::vector<ImageProblemRow> ReadImageProblems() const;

  StageRunId BeginStageRun(const StageRunRow& row);
  void EndStageRun(StageRunId run_id, const std::string& outcome, const std::string& message);
  std::vector<StageRunRow> ReadStageRuns() const;

  std::int64_t CountRows(const std::string& table) const;
  // SQLite's own integrity check ("ok" when the file is sound).
  std::string IntegrityCheck() const;

  // Runs SQL that returns nothing; throws InternalError naming the database on failure.
  void Execute(const std::string& sql) const;

 private:
  Database(sqlite3* handle, std::string path);
  void MigrateToCurrentVersion(int from_version);

  sqlite3* handle_ = nullptr;
  std::string path_;
};

}  // namespace benthic
