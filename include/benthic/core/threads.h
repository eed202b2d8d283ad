#pragma once
// The thread count used by all of benthic's parallel code. Parallel loops use oneTBB; a
// ThreadLimit in scope caps every TBB algorithm in the process at that many threads.
#include <memory>

namespace benthic {

// 0 means one thread per core.
int ResolveThreadCount(int requested);

class ThreadLimit {
 public:
  explicit ThreadLimit(int requested);
  ~ThreadLimit();
  int Count() const { return count_; }

 private:
  struct Control;  // holds the tbb::global_control
  int count_;
  std::unique_ptr<Control> control_;
};

}  // namespace benthic
