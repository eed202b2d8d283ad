#include "testing/testing.h"

#include <fcntl.h>
#include <sys/mount.h>
#include <sys/statvfs.h>
#include <sys/resource.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <sstream>
#include <thread>

#include "benthic/core/error.h"

namespace fs = std::filesystem;

extern char** environ;

namespace benthic::testing {

ScratchDir::ScratchDir() {
  std::string pattern = (fs::temp_directory_path() / "benthic-test-XXXXXX").string();
  if (mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("mkdtemp failed");
  path_ = pattern;
}

ScratchDir::~ScratchDir() {
  std::error_code ec;
  fs::remove_all(path_, ec);
}

std::string SharedData(const std::string& name) {
  const fs::path path = fs::path(BENTHIC_SOURCE_DIR) / ".." / "shared" / "data" / name;
  std::error_code ec;
  return fs::exists(path, ec) ? fs::weakly_canonical(path).string() : "";
}

void WriteTestImage(const std::string& path, int width, int height, int seed) {
  fs::create_directories(fs::path(path).parent_path());
  cv::Mat image(height, width, CV_8UC3);
  cv::RNG rng(static_cast<uint64_t>(seed) + 1);
  rng.fill(image, cv::RNG::UNIFORM, 0, 256);
  if (!cv::imwrite(path, image)) throw std::runtime_error("cannot write " + path);
}

void WriteTextFile(const std::string& path, const std::string& text) {
  fs::create_directories(fs::path(path).parent_path());
  std::ofstream(path, std::ios::binary) << text;
}

std::string ReadTextFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void RunOk(const std::string& command) {
  const CommandResult r = RunCommand(command);
  ASSERT_EQ(r.exit_code, 0) << command << "\n" << r.err;
}

CommandResult RunCommand(const std::string& command) {
  ScratchDir scratch;
  const std::string out = scratch / "out", err = scratch / "err";
  const int status = std::system((command + " >" + Quote(out) + " 2>" + Quote(err)).c_str());
  CommandResult result;
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  result.out = ReadTextFile(out);
  result.err = ReadTextFile(err);
  return result;
}

namespace {

// The message of the `Error` that `f` throws; a test failure (and "") when it throws none.
template <typename Error>
std::string MessageOf(const std::function<void()>& f, const char* name) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  ADD_FAILURE() << "no " << name;
  return "";
}

}  // namespace

std::string BadInputMessage(const std::function<void()>& f) {
  return MessageOf<BadInput>(f, "BadInput");
}

std::string EnvironmentErrorMessage(const std::function<void()>& f) {
  return MessageOf<EnvironmentError>(f, "EnvironmentError");
}

std::set<std::string> FileNames(const std::string& dir) {
  std::set<std::string> names;
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    names.insert(fs::relative(entry.path(), dir).string());
  }
  return names;
}

bool RunAndKill(const std::vector<std::string>& args, std::chrono::microseconds delay) {
  std::vector<char*> argv;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
  pid_t pid = 0;
  EXPECT_EQ(posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ), 0);
  posix_spawn_file_actions_destroy(&actions);
  std::this_thread::sleep_for(delay);
  const bool running = kill(pid, SIGKILL) == 0;
  int status = 0;
  waitpid(pid, &status, 0);
  return running && WIFSIGNALED(status);
}

std::string Tool(const std::string& name) { return std::string(BENTHIC_TOOLS_DIR) + "/" + name; }

std::string Stage(const std::string& tool, const std::string& project, const std::string& extra) {
  return Quote(Tool(tool)) + " --progress none --project " + Quote(project) + " " + extra;
}

std::string InitStereo(const std::string& project, const std::string& survey) {
  return Quote(Tool("benthic-init")) + " --progress none --project " + Quote(project) +
         " --left " + Quote(survey + "/left") + " --right " + Quote(survey + "/right") +
         " --calibration " + Quote(survey + "/calibration.yaml");
}

std::string Chromium() {
  const CommandResult r = RunCommand("command -v chromium");
  return r.exit_code == 0 ? r.out.substr(0, r.out.find('\n')) : "";
}

std::string Colmap() { return BENTHIC_COLMAP; }

FileSizeLimit::FileSizeLimit(long long bytes) {
  old_handler_ = std::signal(SIGXFSZ, SIG_IGN);
  rlimit limit{};
  getrlimit(RLIMIT_FSIZE, &limit);
  old_soft_ = static_cast<long long>(limit.rlim_cur);
  limit.rlim_cur = static_cast<rlim_t>(bytes);
  if (setrlimit(RLIMIT_FSIZE, &limit) != 0) throw std::runtime_error("setrlimit failed");
}

FileSizeLimit::~FileSizeLimit() {
  rlimit limit{};
  getrlimit(RLIMIT_FSIZE, &limit);
  limit.rlim_cur = static_cast<rlim_t>(old_soft_);
  setrlimit(RLIMIT_FSIZE, &limit);
  std::signal(SIGXFSZ, old_handler_);
}

SmallFilesystem::SmallFilesystem(const std::string& dir, long long bytes) : dir_(dir) {
  fs::create_directories(dir);
  const std::string options = "size=" + std::to_string(bytes);
  mounted_ = ::mount("tmpfs", dir.c_str(), "tmpfs", 0, options.c_str()) == 0;
}

bool SmallFilesystem::MakeReadOnly() {
  return mounted_ && ::mount("tmpfs", dir_.c_str(), "tmpfs", MS_REMOUNT | MS_RDONLY, nullptr) == 0;
}

bool SmallFilesystem::Resize(long long bytes) {
  const std::string options = "size=" + std::to_string(bytes);
  return mounted_ &&
         ::mount("tmpfs", dir_.c_str(), "tmpfs", MS_REMOUNT, options.c_str()) == 0;
}

long long SmallFilesystem::UsedBytes() const {
  struct statvfs info {};
  if (!mounted_ || ::statvfs(dir_.c_str(), &info) != 0) return -1;
  return static_cast<long long>(info.f_blocks - info.f_bfree) *
         static_cast<long long>(info.f_frsize);
}

void SmallFilesystem::Unmount() {
  if (mounted_) ::umount2(dir_.c_str(), MNT_DETACH);
  mounted_ = false;
}

SmallFilesystem::~SmallFilesystem() { Unmount(); }

std::string Quote(const std::string& text) {
  std::string out = "'";
  for (const char c : text) {
    if (c == '\'') {
      out += "'\\''";
    } else {
      out += c;
    }
  }
  return out + "'";
}

}  // namespace benthic::testing
