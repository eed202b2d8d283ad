#include "benthic/core/project.h"

#include <filesystem>

#include "benthic/core/atomic_file.h"
#include "benthic/core/error.h"

namespace fs = std::filesystem;

namespace benthic {

std::string DatabasePathOf(const std::string& project_dir) {
  return (fs::path(project_dir) / kDatabaseFileName).string();
}

bool ProjectExists(const std::string& project_dir) {
  std::error_code ec;
  return fs::exists(DatabasePathOf(project_dir), ec);
}

Project Project::Open(const std::string& project_dir) {
  if (!fs::is_directory(project_dir)) {
    throw BadInput(project_dir + ": no such project directory (create one with benthic-init)");
  }
  if (!ProjectExists(project_dir)) {
    throw BadInput(project_dir + ": not a benthic project (no " + kDatabaseFileName +
                   "; create one with benthic-init)");
  }
  return Project(project_dir, Database::Open(DatabasePathOf(project_dir)));
}

std::string Project::ImageRoot() const {
  const auto root = db_.Meta("image_root");
  if (!root) throw BadInput(db_.Path() + ": benthic_meta has no image_root");
  return *root;
}

std::string Project::Mode() const { return db_.Meta("mode").value_or("mono"); }

std::map<ImageId, std::string> Project::VariantPaths(const std::string& variant) const {
  std::map<ImageId, std::string> paths;
  for (const auto& v : db_.ReadImageVariants(variant)) {
    paths[v.image_id] = (fs::path(dir_) / v.path).string();
  }
  return paths;
}

std::string Project::ImagePath(const ImageRow& image) const {
  return (fs::path(ImageRoot()) / image.name).string();
}

namespace {
Database CreateTemporaryDatabase(const std::string& final_path, std::string* temporary) {
  RemoveStaleTemporaries(final_path);
  *temporary = TemporaryPathFor(final_path);
  return Database::Create(*temporary);
}
}  // namespace

PendingDatabase::PendingDatabase(const std::string& project_dir)
    : final_path_(DatabasePathOf(project_dir)),
      db_(CreateTemporaryDatabase(final_path_, &temporary_path_)) {}

PendingDatabase::~PendingDatabase() {
  if (committed_) return;
  db_.Close();
  std::error_code ec;
  fs::remove(temporary_path_, ec);
  fs::remove(temporary_path_ + "-journal", ec);
}

void PendingDatabase::Commit() {
  db_.Close();
  // A journal left by a killed writer of the old database would otherwise be replayed into the
  // new one at its first open.
  Database::RollBackHotJournal(final_path_);
  CommitTemporary(temporary_path_, final_path_);
  committed_ = true;
}

}  // namespace benthic
