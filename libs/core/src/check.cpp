#include "aerie/core/check.hpp"

#include <cstring>
#include <string>

namespace aerie {

void invariant_failed(const char* file, int line, const char* condition, const char* what) {
  const char* slash = std::strrchr(file, '/');
  const char* name = slash != nullptr ? slash + 1 : file;
  throw InvariantViolation("invariant violated at " + std::string(name) + ":" +
                           std::to_string(line) + " (" + condition + "): " + what);
}

}  // namespace aerie
