#include "benthic/core/atomic_file.h"

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>

#include "benthic/core/error.h"

namespace fs = std::filesystem;

namespace benthic {
namespace {

void SyncPath(const std::string& path, int flags) {
  const int fd = ::open(path.c_str(), flags);
  if (fd < 0) return;  // syncing is best effort on file systems that refuse it
  ::fsync(fd);
  ::close(fd);
}

// ".<stem>.tmp-" and "<extension>": a temporary keeps the target's extension, so that writers
// that pick the format by extension (OpenImageIO, OpenMesh) write the right one.
// Built by appending: GCC 12 warns falsely (-Wrestrict) on "." + std::string&&.
std::string TemporaryPrefix(const std::string& path) {
  std::string prefix = ".";
  prefix += fs::path(path).stem().string();
  prefix += ".tmp-";
  return prefix;
}

// The pid in a temporary's name ".<stem>.tmp-<pid>-<n><ext>", or 0 when it is not one.
long TemporaryPid(const std::string& name) {
  if (name.empty() || name[0] != '.') return 0;
  const std::size_t at = name.rfind(".tmp-");
  if (at == std::string::npos || at == 0) return 0;
  char* end = nullptr;
  const long pid = std::strtol(name.c_str() + at + 5, &end, 10);
  return pid > 0 && end && *end == '-' ? pid : 0;
}

bool IsAlive(long pid) { return pid == ::getpid() || ::kill(pid, 0) == 0 || errno == EPERM; }

// ".<name><suffix>", built by appending (see TemporaryPrefix).
std::string HiddenName(const fs::path& path, const char* suffix) {
  std::string name = ".";
  name += path.filename().string();
  name += suffix;
  return name;
}

}  // namespace

// Killed runs' staging folders go, and so do their moved-aside folders (PutFolderInPlace's
// ".<name>.old-<pid>"), which are put back instead when `dir` is missing: a run killed between
// PutFolderInPlace's two renames.
std::string StagingFolderFor(const std::string& dir) {
  const fs::path out(dir);
  const fs::path parent = out.parent_path().empty() ? fs::path(".") : out.parent_path();
  const std::string prefix = HiddenName(out, ".partial-");
  const std::string old_prefix = HiddenName(out, ".old-");
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(parent, ec)) {  // leftovers of killed runs
    const std::string name = entry.path().filename().string();
    const bool partial = name.rfind(prefix, 0) == 0;
    if (!partial && name.rfind(old_prefix, 0) != 0) continue;
    const long pid =
        std::strtol(name.c_str() + (partial ? prefix : old_prefix).size(), nullptr, 10);
    if (pid <= 0 || IsAlive(pid)) continue;  // a running process may still be writing it
    std::error_code removing;
    if (!partial && !fs::exists(out, removing)) {
      fs::rename(entry.path(), out, removing);  // killed between PutFolderInPlace's renames
    } else {
      fs::remove_all(entry.path(), removing);
    }
  }
  return (parent / (prefix + std::to_string(::getpid()))).string();
}

void PutFolderInPlace(const std::string& staging, const std::string& dir) {
  const fs::path out(dir);
  std::error_code ec;
  if (fs::exists(out, ec)) {
    const fs::path old = out.parent_path() / (HiddenName(out, ".old-") + std::to_string(::getpid()));
    fs::rename(out, old);
    try {
      fs::rename(staging, out);
    } catch (const fs::filesystem_error&) {
      fs::rename(old, out);  // put the previous folder back
      throw;
    }
    fs::remove_all(old, ec);
  } else {
    fs::rename(staging, out);
  }
}

std::string TemporaryPathFor(const std::string& path) {
  static std::atomic<int> counter{0};
  const fs::path p(path);
  std::string name = TemporaryPrefix(path);
  name += std::to_string(::getpid()) + "-" + std::to_string(counter++);
  name += p.extension().string();
  return (p.parent_path() / name).string();
}

void RemoveStaleTemporaries(const std::string& path) {
  const fs::path p(path);
  const fs::path dir = p.parent_path().empty() ? fs::path(".") : p.parent_path();
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return;
  const std::string prefix = TemporaryPrefix(path);
  const std::string extension = p.extension().string();
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    const bool ours = name.rfind(prefix, 0) == 0 && name.size() >= prefix.size() + extension.size();
    // "<...>.db" and, for SQLite, "<...>.db-journal"
    if (!ours || (name.compare(name.size() - extension.size(), extension.size(), extension) != 0 &&
                  name.find(extension + "-journal") == std::string::npos)) {
      continue;
    }
    // Only a dead process's files: this process's and live ones' may still be in use.
    const long pid = std::strtol(name.c_str() + prefix.size(), nullptr, 10);
    if (pid > 0 && !IsAlive(pid)) fs::remove(entry.path(), ec);
  }
}

int RemoveStaleTemporariesIn(const std::string& dir) {
  std::error_code ec;
  int removed = 0;
  for (auto it = fs::recursive_directory_iterator(dir, fs::directory_options::skip_permission_denied, ec);
       !ec && it != fs::recursive_directory_iterator(); it.increment(ec)) {
    const long pid = TemporaryPid(it->path().filename().string());
    if (pid > 0 && it->is_regular_file(ec) && !IsAlive(pid)) {
      std::error_code removing;
      removed += fs::remove(it->path(), removing) ? 1 : 0;
    }
  }
  return removed;
}

void CommitTemporary(const std::string& temporary, const std::string& path) {
  // A late write error (a full disk, a network file system) surfaces at fsync.
  const int fd = ::open(temporary.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd >= 0) {
    const bool synced = ::fsync(fd) == 0 || errno == EINVAL || errno == EROFS;
    const int error_number = errno;
    ::close(fd);
    if (!synced) {
      ::unlink(temporary.c_str());
      ThrowFileError(path + ": cannot write", error_number);
    }
  }
  if (std::rename(temporary.c_str(), path.c_str()) != 0) {
    const int error_number = errno;
    ::unlink(temporary.c_str());
    ThrowFileError(path + ": cannot replace the file", error_number);
  }
  const fs::path dir = fs::path(path).parent_path();
  SyncPath(dir.empty() ? "." : dir.string(), O_RDONLY | O_DIRECTORY);
}

namespace {

// Closes `fd`, removes `temporary` and throws the class of `error_number`.
[[noreturn]] void Abandon(int fd, const std::string& temporary, const std::string& path,
                          int error_number) {
  ::close(fd);
  ::unlink(temporary.c_str());
  ThrowFileError(path + ": cannot write", error_number);
}

}  // namespace

void WriteFileAtomic(const std::string& path, std::string_view contents) {
  const std::string temporary = TemporaryPathFor(path);
  const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) ThrowFileError(path + ": cannot write", errno);
  std::size_t written = 0;
  while (written < contents.size()) {
    const ssize_t n = ::write(fd, contents.data() + written, contents.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) Abandon(fd, temporary, path, n < 0 ? errno : ENOSPC);
    written += static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0 && errno != EINVAL) Abandon(fd, temporary, path, errno);
  if (::close(fd) != 0) {
    const int error_number = errno;
    ::unlink(temporary.c_str());
    ThrowFileError(path + ": cannot write", error_number);
  }
  CommitTemporary(temporary, path);
}

void CheckDirectoryCanBeWritten(const std::string& dir) {
  std::error_code ec;
  fs::path existing = fs::absolute(dir, ec).lexically_normal();
  while (!existing.empty() && !fs::exists(existing, ec)) {
    if (existing == existing.parent_path()) break;
    existing = existing.parent_path();
  }
  if (!fs::is_directory(existing, ec)) {
    throw BadInput(dir + ": cannot be a folder: " + existing.string() + " is not a directory");
  }
  // access(W_OK) says yes to root even where writing fails: try a real file instead.
  const std::string probe = TemporaryPathFor((existing / "write-probe").string());
  const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd < 0) ThrowFileError(dir + ": cannot write there (" + existing.string() + ")", errno);
  ::close(fd);
  ::unlink(probe.c_str());
}

}  // namespace benthic
