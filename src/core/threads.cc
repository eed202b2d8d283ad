#include "benthic/core/threads.h"

#include <tbb/global_control.h>
#include <tbb/info.h>

#include <string>

#include "benthic/core/error.h"

namespace benthic {

int ResolveThreadCount(int requested) {
  if (requested < 0) {
    throw BadInput("--threads is " + std::to_string(requested) +
                   "; it must be 0 (one per core) or a positive count");
  }
  return requested == 0 ? tbb::info::default_concurrency() : requested;
}

struct ThreadLimit::Control {
  tbb::global_control control;
};

ThreadLimit::ThreadLimit(int requested)
    : count_(ResolveThreadCount(requested)),
      control_(new Control{tbb::global_control(tbb::global_control::max_allowed_parallelism,
                                               static_cast<std::size_t>(count_))}) {}

ThreadLimit::~ThreadLimit() = default;

}  // namespace benthic
