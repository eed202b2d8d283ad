#pragma once
// The two error channels of benthic.
//
//  - BadInput: the user gave something wrong (a missing file, a malformed calibration, a bad
//    option value). The message names the file or option, says what is wrong and what to do.
//    Tools exit with code 2.
//  - InternalError: a broken invariant or a failed operation that is not the user's fault
//    (a failed SQLite statement, an impossible state). Tools exit with code 1.
//
// Library code throws; each tool's main catches once (see core/tool.h).
#include <stdexcept>
#include <string>

namespace benthic {

class BadInput : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class InternalError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Exit codes shared by every executable.
enum ExitCode : int { kExitSuccess = 0, kExitFailure = 1, kExitBadInput = 2 };

// Throws InternalError with `what` when `condition` is false.
inline void Ensure(bool condition, const std::string& what) {
  if (!condition) throw InternalError(what);
}

}  // namespace benthic
