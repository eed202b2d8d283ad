// The errno classification of core/error.h.
#include "benthic/core/error.h"

#include <cerrno>
#include <cstring>

namespace benthic {

bool IsEnvironmentErrno(int error_number) {
  switch (error_number) {
    case ENOSPC:
    case EDQUOT:
    case EFBIG:
    case EIO:
    case EROFS:
    case EACCES:
    case EPERM:
    case ENOMEM:
    case EMFILE:
    case ENFILE:
    case ETXTBSY:
      return true;
    default:
      return false;
  }
}

void ThrowFileError(const std::string& what, int error_number) {
  const std::string message = what + ": " + std::strerror(error_number);
  if (IsEnvironmentErrno(error_number)) throw EnvironmentError(message);
  throw BadInput(message);
}

}  // namespace benthic
