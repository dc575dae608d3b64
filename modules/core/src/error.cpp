#include "evermap/core/error.h"

#include <cstring>

namespace evermap {

std::string ErrnoMessage(const std::string& what, int errno_value) {
  return what + ": " + std::strerror(errno_value);
}

}  // namespace evermap
