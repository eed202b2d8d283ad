#pragma once
// The error classes of benthic, defined once here and mapped to exit codes by the tool runner
// (core/tool.h):
//
//  - BadInput: the user gave something wrong (a missing file, a malformed calibration, a bad
//    option value, a corrupt project file). The message names the file or option, says what is
//    wrong and what to do. Exit code 2.
//  - EnvironmentError: the input is fine but the machine refused: a full disk, a file size
//    limit, no permission, a read-only file system, an I/O error, too little memory. The message
//    names the file and the system's reason. Exit code 1, printed as it is.
//  - InternalError: a broken invariant, i.e. a bug of benthic. Exit code 1, printed after
//    "internal error:".
//
// Library code throws; each tool's main catches once (see core/tool.h).
#include <stdexcept>
#include <string>

namespace benthic {

class BadInput : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class EnvironmentError : public std::runtime_error {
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

// True for the errno values that say the machine refused rather than the path being wrong:
// ENOSPC, EDQUOT, EFBIG, EIO, EROFS, EACCES, EPERM, ENOMEM, EMFILE, ENFILE, ETXTBSY.
bool IsEnvironmentErrno(int error_number);

// Throws the class of `error_number` (errno) with "<what>: <strerror>": EnvironmentError for the
// values above, BadInput for the others (a missing folder, a path through a file, ...). `what`
// names the file and the operation, e.g. "out/metrics.json: cannot write".
[[noreturn]] void ThrowFileError(const std::string& what, int error_number);

}  // namespace benthic
