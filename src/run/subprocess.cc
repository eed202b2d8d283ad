#include "benthic/run/process.h"

#include <poll.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <csignal>
#include <filesystem>

#include "benthic/core/error.h"

namespace benthic {
namespace {

// A pipe's read end and the part of a line read so far.
struct Stream {
  int fd = -1;
  std::string pending;
  const LineHandler* handler = nullptr;

  // Reads what is there; false at the end of the stream (the rest is handed on as a line).
  bool Read() {
    std::array<char, 8192> buffer;
    const ssize_t n = ::read(fd, buffer.data(), buffer.size());
    if (n < 0 && (errno == EINTR || errno == EAGAIN)) return true;
    if (n <= 0) {
      if (!pending.empty()) (*handler)(pending);
      pending.clear();
      ::close(fd);
      fd = -1;
      return false;
    }
    pending.append(buffer.data(), static_cast<std::size_t>(n));
    std::size_t start = 0;
    for (std::size_t end; (end = pending.find('\n', start)) != std::string::npos; start = end + 1) {
      (*handler)(pending.substr(start, end - start));
    }
    pending.erase(0, start);
    return true;
  }
};

// In the child: a stage must not outlive a benthic-run that was killed (a rerun would find it
// still writing), so it is sent SIGTERM when its parent dies.
[[noreturn]] void ExecChild(const std::vector<std::string>& argv, int out, int err, pid_t parent) {
  ::prctl(PR_SET_PDEATHSIG, SIGTERM);
  if (::getppid() != parent) _exit(128 + SIGTERM);  // the parent died before prctl
  ::dup2(out, STDOUT_FILENO);
  ::dup2(err, STDERR_FILENO);
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  ::execv(args[0], args.data());
  _exit(127);  // execv failed: the parent reports it
}

}  // namespace

ProcessResult RunProcess(const std::vector<std::string>& argv, const LineHandler& on_stdout,
                         const LineHandler& on_stderr) {
  Ensure(!argv.empty(), "RunProcess: no program");
  if (::access(argv[0].c_str(), X_OK) != 0) return {127, false};
  int out[2];
  int err[2];
  if (::pipe(out) != 0 || ::pipe(err) != 0) throw std::runtime_error("cannot create a pipe");
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error("cannot start " + argv[0] + " (fork failed)");
  if (pid == 0) {
    ::close(out[0]);
    ::close(err[0]);
    ExecChild(argv, out[1], err[1], parent);
  }
  ::close(out[1]);
  ::close(err[1]);
  std::array<Stream, 2> streams{Stream{out[0], {}, &on_stdout}, Stream{err[0], {}, &on_stderr}};
  while (streams[0].fd >= 0 || streams[1].fd >= 0) {
    std::array<pollfd, 2> fds{};
    for (int i = 0; i < 2; ++i) fds[i] = {streams[i].fd, POLLIN, 0};
    if (::poll(fds.data(), 2, -1) < 0) {
      if (errno == EINTR) continue;
      throw std::runtime_error("poll failed while reading " + argv[0]);
    }
    for (int i = 0; i < 2; ++i) {
      if (streams[i].fd >= 0 && (fds[i].revents & (POLLIN | POLLHUP | POLLERR))) {
        streams[i].Read();
      }
    }
  }
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (WIFSIGNALED(status)) return {128 + WTERMSIG(status), true};
  return {WEXITSTATUS(status), true};
}

std::string ExecutableDir() {
  std::error_code error;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", error);
  if (error) throw std::runtime_error("cannot find this executable's folder (/proc/self/exe)");
  return self.parent_path().string();
}

}  // namespace benthic
