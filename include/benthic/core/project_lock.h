#pragma once
// One writer at a time in a project: an advisory lock (flock) on <project>/.benthic.lock, taken
// by the tool runner (core/tool.h) for every stage that works in a project and held until the
// tool ends (the system releases it when the process dies, so a killed run never blocks the
// next). The lock file says who holds it: "<executable> pid <pid> since <UTC time>". A second
// writer refuses at once (BadInput, exit 2) with that line; it does not wait.
//
// The lock file stays in the project (removing a lock file is a race); benthic-init's lock on a
// folder it makes for a new project removes both again when the run leaves nothing else there.
#include <string>

namespace benthic {

inline constexpr const char* kProjectLockFileName = ".benthic.lock";
// benthic-run's own lock: one benthic-run per project at a time, while its stages, each a process
// of its own, take the project's lock in turn.
inline constexpr const char* kRunLockFileName = ".benthic-run.lock";

class ProjectLock {
 public:
  // Locks `project_dir` for `holder` (the executable). A missing folder is made when `create`
  // (benthic-init), else nothing is locked (the stage then refuses the missing project). Throws
  // BadInput naming the folder and the holder when another process holds the lock. `file_name`
  // is the lock file in the folder.
  ProjectLock(const std::string& project_dir, const std::string& holder, bool create,
              const char* file_name = kProjectLockFileName);
  ~ProjectLock();
  ProjectLock(const ProjectLock&) = delete;
  ProjectLock& operator=(const ProjectLock&) = delete;

 private:
  std::string dir_;
  const char* file_name_;
  int fd_ = -1;
  bool made_dir_ = false;  // this lock made the folder: removed again if left empty
};

}  // namespace benthic
