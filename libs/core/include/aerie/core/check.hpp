#pragma once
/// `AERIE_CHECK(condition, what)`: an invariant checked in every build,
/// Release included, unlike `assert`. For the conditions whose violation
/// would loop forever (a scheduler task with a zero period) or touch memory
/// that is not there (sampling an empty trajectory): a violation is a bug,
/// and the program stops with where and what rather than hang or corrupt.
/// It throws `InvariantViolation`, which `aerie`'s main reports as an
/// internal error (exit 3, docs/outputs.md).

#include <stdexcept>

namespace aerie {

class InvariantViolation : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

/// Throws InvariantViolation naming the source file (its name only), the
/// line, the condition and what it means.
[[noreturn]] void invariant_failed(const char* file, int line, const char* condition,
                                   const char* what);

}  // namespace aerie

#define AERIE_CHECK(condition, what)                                     \
  do {                                                                   \
    if (!(condition)) {                                                  \
      ::aerie::invariant_failed(__FILE__, __LINE__, #condition, (what)); \
    }                                                                    \
  } while (false)
