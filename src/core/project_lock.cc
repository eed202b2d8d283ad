// The project's advisory lock (project_lock.h).
#include "benthic/core/project_lock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <filesystem>
#include <string>

#include "benthic/core/atomic_file.h"
#include "benthic/core/error.h"
#include "benthic/core/logging.h"

namespace fs = std::filesystem;

namespace benthic {
namespace {

std::string ReadHolder(int fd) {
  char text[256] = {};
  const ssize_t n = ::pread(fd, text, sizeof text - 1, 0);
  std::string holder = n > 0 ? std::string(text, static_cast<std::size_t>(n)) : "";
  while (!holder.empty() && (holder.back() == '\n' || holder.back() == ' ')) holder.pop_back();
  return holder.empty() ? "another benthic run" : holder;
}

// True when `fd` is still the file at `path` (not one removed by a benthic-init that made the
// folder and failed, between our open and our lock).
bool StillThere(int fd, const std::string& path) {
  struct stat opened {}, now {};
  return ::fstat(fd, &opened) == 0 && ::stat(path.c_str(), &now) == 0 &&
         opened.st_ino == now.st_ino && opened.st_dev == now.st_dev;
}

}  // namespace

ProjectLock::ProjectLock(const std::string& project_dir, const std::string& holder, bool create,
                         const char* file_name)
    : dir_(project_dir), file_name_(file_name) {
  std::error_code ec;
  if (!fs::is_directory(dir_, ec)) {
    if (!create) return;
    CheckDirectoryCanBeWritten(dir_);  // names a path through a file, as the stage would
    made_dir_ = fs::create_directories(dir_, ec);
    if (ec) ThrowFileError(dir_ + ": cannot make the project folder", ec.value());
  }
  const std::string path = (fs::path(dir_) / file_name_).string();
  for (int attempt = 0; attempt < 10 && fd_ < 0; ++attempt) {
    int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    const int open_error = errno;
    // A read-only project: locked all the same, so that the stage's first write says why.
    if (fd < 0 && (open_error == EROFS || open_error == EACCES)) {
      fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    }
    if (fd < 0) ThrowFileError(path + ": cannot open the project's lock", open_error);
    if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
      const int error_number = errno;
      const std::string other = ReadHolder(fd);
      ::close(fd);
      if (error_number != EWOULDBLOCK) ThrowFileError(path + ": cannot lock the project", error_number);
      throw BadInput(dir_ + ": the project is in use by " + other + " (" + path +
                     "): one run at a time may change a project; wait for it to end");
    }
    if (StillThere(fd, path)) {
      fd_ = fd;
    } else {
      ::close(fd);  // locked a removed file: open the new one
    }
  }
  Ensure(fd_ >= 0, path + ": the lock file keeps being replaced");
  const std::string line = holder + " pid " + std::to_string(::getpid()) + " since " +
                           UtcNowIso8601() + "\n";
  // Who holds it is a courtesy to the next run: a failed write does not stop this one.
  if (::ftruncate(fd_, 0) != 0 || ::pwrite(fd_, line.data(), line.size(), 0) < 0) {
    spdlog::debug("{}: cannot write the holder into the lock file", path);
  }
}

ProjectLock::~ProjectLock() {
  if (fd_ < 0) return;
  if (made_dir_) {  // a new project's folder that the run left empty: no trace of it
    std::error_code ec;
    const fs::path lock = fs::path(dir_) / file_name_;
    bool only_lock = true;
    for (const auto& entry : fs::directory_iterator(dir_, ec)) {
      only_lock = only_lock && entry.path().filename() == file_name_;
    }
    if (!ec && only_lock) {
      fs::remove(lock, ec);
      fs::remove(dir_, ec);
    }
  }
  ::close(fd_);
}

}  // namespace benthic
