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

std::string ErrnoText() { return std::strerror(errno); }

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

// ".<name><suffix>", built by appending (see TemporaryPrefix).
std::string HiddenName(const fs::path& path, const char* suffix) {
  std::string name = ".";
  name += path.filename().string();
  name += suffix;
  return name;
}

}  // namespace

std::string StagingFolderFor(const std::string& dir) {
  const fs::path out(dir);
  const fs::path parent = out.parent_path().empty() ? fs::path(".") : out.parent_path();
  const std::string prefix = HiddenName(out, ".partial-");
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(parent, ec)) {  // leftovers of killed runs
    const std::string name = entry.path().filename().string();
    if (name.rfind(prefix, 0) != 0) continue;
    const long pid = std::strtol(name.c_str() + prefix.size(), nullptr, 10);
    const bool alive = pid > 0 && (::kill(pid, 0) == 0 || errno == EPERM);
    if (!alive) fs::remove_all(entry.path(), ec);  // a running process may still be writing it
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
    const bool alive = pid > 0 && (pid == ::getpid() || ::kill(pid, 0) == 0 || errno == EPERM);
    if (!alive) fs::remove(entry.path(), ec);
  }
}

void CommitTemporary(const std::string& temporary, const std::string& path) {
  SyncPath(temporary, O_RDONLY);
  if (std::rename(temporary.c_str(), path.c_str()) != 0) {
    const std::string reason = ErrnoText();
    ::unlink(temporary.c_str());
    throw BadInput(path + ": cannot replace the file: " + reason);
  }
  const fs::path dir = fs::path(path).parent_path();
  SyncPath(dir.empty() ? "." : dir.string(), O_RDONLY | O_DIRECTORY);
}

void WriteFileAtomic(const std::string& path, std::string_view contents) {
  const std::string temporary = TemporaryPathFor(path);
  const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw BadInput(path + ": cannot write: " + ErrnoText());
  std::size_t written = 0;
  while (written < contents.size()) {
    const ssize_t n = ::write(fd, contents.data() + written, contents.size() - written);
    if (n < 0) {
      const std::string reason = ErrnoText();
      ::close(fd);
      ::unlink(temporary.c_str());
      throw BadInput(path + ": cannot write: " + reason);
    }
    written += static_cast<std::size_t>(n);
  }
  // A late write error (a full disk, a network file system) surfaces at fsync or close.
  if (::fsync(fd) != 0 && errno != EINVAL) {
    const std::string reason = ErrnoText();
    ::close(fd);
    ::unlink(temporary.c_str());
    throw BadInput(path + ": cannot write: " + reason);
  }
  if (::close(fd) != 0) {
    const std::string reason = ErrnoText();
    ::unlink(temporary.c_str());
    throw BadInput(path + ": cannot write: " + reason);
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
  if (fd < 0) {
    throw BadInput(dir + ": cannot write there (" + existing.string() + ": " + ErrnoText() + ")");
  }
  ::close(fd);
  ::unlink(probe.c_str());
}

}  // namespace benthic
