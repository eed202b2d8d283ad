#pragma once
// Helpers shared by benthic's tests: scratch folders, the real data in ../shared/data, writing
// small images, and running the executables.
#include <gtest/gtest.h>

#include <chrono>
#include <functional>
#include <set>
#include <string>
#include <vector>

namespace benthic::testing {

// A fresh folder under the build's temporary area, removed when the object goes.
class ScratchDir {
 public:
  ScratchDir();
  ~ScratchDir();
  const std::string& Path() const { return path_; }
  std::string operator/(const std::string& name) const { return path_ + "/" + name; }

 private:
  std::string path_;
};

// ../shared/data/<name> beside the source tree, or "" when that folder is absent.
std::string SharedData(const std::string& name);
// Skips the current test with a message when ../shared/data/<name> is absent.
#define BENTHIC_REQUIRE_SHARED_DATA(var, name)                                           \
  const std::string var = ::benthic::testing::SharedData(name);                          \
  if (var.empty()) GTEST_SKIP() << "../shared/data/" << name << " is absent: skipping"

// Writes a width x height 8-bit image with a deterministic texture (PNG, JPEG, TIFF by
// extension); creates the parent folder.
void WriteTestImage(const std::string& path, int width, int height, int seed = 0);
void WriteTextFile(const std::string& path, const std::string& text);
std::string ReadTextFile(const std::string& path);  // byte for byte

struct CommandResult {
  int exit_code = -1;
  std::string out;  // stdout
  std::string err;  // stderr
};
// Runs `command` through /bin/sh, capturing stdout and stderr.
CommandResult RunCommand(const std::string& command);
// RunCommand that must succeed: a fatal failure of the calling test (with the command and its
// stderr) when it exits non-zero.
void RunOk(const std::string& command);
// Starts `args` (the executable's path first; stderr to /dev/null), kills it with SIGKILL after
// `delay`; true when it was still running then (false: it had already finished).
bool RunAndKill(const std::vector<std::string>& args, std::chrono::microseconds delay);

// The path of a built benthic executable, e.g. Tool("benthic-init").
std::string Tool(const std::string& name);
// The command line of a stage on a project, quiet: `<tool> --progress none --project P extra`.
std::string Stage(const std::string& tool, const std::string& project, const std::string& extra = "");
// benthic-init of a stereo project from a benthic-synth survey (left/, right/, calibration.yaml).
std::string InitStereo(const std::string& project, const std::string& survey);
// Headless Chromium, or "" when it is not installed.
std::string Chromium();
// The real colmap program, or "" when it is not installed.
std::string Colmap();
// The message of the BadInput that `f` throws; a test failure (and "") when it throws none.
std::string BadInputMessage(const std::function<void()>& f);
// The same for EnvironmentError (a full disk, a read-only file system).
std::string EnvironmentErrorMessage(const std::function<void()>& f);
// Every file and folder below `dir`, relative to it.
std::set<std::string> FileNames(const std::string& dir);

// Fault injection for the disk-full cases.
// While a FileSizeLimit lives, a write that would make any file of this process larger than
// `bytes` fails with EFBIG (RLIMIT_FSIZE; SIGXFSZ is ignored meanwhile), as a full disk fails
// it: every writer must report it.
class FileSizeLimit {
 public:
  explicit FileSizeLimit(long long bytes);
  ~FileSizeLimit();
  FileSizeLimit(const FileSizeLimit&) = delete;
  FileSizeLimit& operator=(const FileSizeLimit&) = delete;

 private:
  long long old_soft_ = 0;
  void (*old_handler_)(int) = nullptr;
};
// A tmpfs of `bytes` mounted on the folder `dir` (made if missing) for as long as it lives: a
// real small, then full, file system. Needs root (CAP_SYS_ADMIN); Mounted() says whether it
// could be mounted, so tests skip without it.
class SmallFilesystem {
 public:
  SmallFilesystem(const std::string& dir, long long bytes);
  ~SmallFilesystem();
  SmallFilesystem(const SmallFilesystem&) = delete;
  SmallFilesystem& operator=(const SmallFilesystem&) = delete;
  bool Mounted() const { return mounted_; }
  // Remounts it read-only (a read-only project); false when that fails.
  bool MakeReadOnly();
  // Remounts it with room for `bytes` in all (what it holds stays); false when that fails,
  // e.g. below what it already holds.
  bool Resize(long long bytes);
  // The bytes its files take now (whole pages, as the size counts them).
  long long UsedBytes() const;
  void Unmount();

 private:
  std::string dir_;
  bool mounted_ = false;
};

// Single-quotes for the shell.
std::string Quote(const std::string& text);

}  // namespace benthic::testing
