#pragma once
// A benthic project: one directory that every stage reads and writes.
//
//   <project>/database.db   the single source of truth (see core/database.h)
//   <project>/images/...    images benthic writes (colour-corrected copies, later stages)
//   <project>/sparse/ ...   later stages' outputs
//
// Original images are referenced, never copied or changed: images.name is relative to the
// image root stored in benthic_meta (key image_root, an absolute path), so that
//   colmap <command> --database_path <project>/database.db --image_path <image root>
// finds the same files.
#include <map>
#include <string>

#include "benthic/core/database.h"

namespace benthic {

inline constexpr const char* kDatabaseFileName = "database.db";

std::string DatabasePathOf(const std::string& project_dir);
// True when `project_dir` holds a database.db.
bool ProjectExists(const std::string& project_dir);

struct RunInfo;

class Project {
 public:
  // Opens an existing project; BadInput naming the directory when it is not one.
  static Project Open(const std::string& project_dir);

  Database& Db() { return db_; }
  const Database& Db() const { return db_; }
  const std::string& Dir() const { return dir_; }
  std::string ImageRoot() const;
  std::string Mode() const;  // "stereo" or "mono"
  // Absolute path of an image of this project.
  std::string ImagePath(const ImageRow& image) const;
  // Absolute path of each image's `variant` copy (image_variants, e.g. "colour") where the
  // project has one; images without one are left out.
  std::map<ImageId, std::string> VariantPaths(const std::string& variant) const;

 private:
  Project(std::string dir, Database db) : dir_(std::move(dir)), db_(std::move(db)) {}
  std::string dir_;
  Database db_;
};

// A new database built beside <project>/database.db and put in place by one atomic rename, so
// that a run killed at any point leaves either no project or the previous one, never a partial
// one. Leftover temporaries of killed runs are removed when the next one starts.
class PendingDatabase {
 public:
  explicit PendingDatabase(const std::string& project_dir);
  ~PendingDatabase();  // removes the temporary file unless committed
  PendingDatabase(const PendingDatabase&) = delete;
  PendingDatabase& operator=(const PendingDatabase&) = delete;

  Database& Db() { return db_; }
  void Commit();

 private:
  std::string final_path_;
  std::string temporary_path_;
  Database db_;
  bool committed_ = false;
};

}  // namespace benthic
