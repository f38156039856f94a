#pragma once
/// `Result<T>`: the value of an operation that can fail for an expected reason
/// (bad input, infeasible request). Library code returns it instead of throwing
/// (docs/architecture.md, "Errors"); the message is one sentence naming what, where and what
/// was expected, ready to be shown to a user.

#include <string>
#include <utility>
#include <variant>

#include "aerie/core/check.hpp"

namespace aerie {

struct Error {
  std::string message;
};

template <class T>
class [[nodiscard]] Result {
 public:
  Result(T value) : v_(std::move(value)) {}      // NOLINT(google-explicit-constructor)
  Result(Error error) : v_(std::move(error)) {}  // NOLINT(google-explicit-constructor)

  [[nodiscard]] bool ok() const { return v_.index() == 0; }
  explicit operator bool() const { return ok(); }

  [[nodiscard]] const T& value() const& {
    AERIE_CHECK(ok(), "the value of a Result that holds an error");
    return std::get<0>(v_);
  }
  [[nodiscard]] T& value() & {
    AERIE_CHECK(ok(), "the value of a Result that holds an error");
    return std::get<0>(v_);
  }
  [[nodiscard]] T&& value() && {
    AERIE_CHECK(ok(), "the value of a Result that holds an error");
    return std::get<0>(std::move(v_));
  }
  [[nodiscard]] const T& operator*() const& { return value(); }
  [[nodiscard]] const T* operator->() const { return &value(); }

  [[nodiscard]] const Error& error() const {
    AERIE_CHECK(!ok(), "the error of a Result that holds a value");
    return std::get<1>(v_);
  }

 private:
  std::variant<T, Error> v_;
};

/// The result of an operation that produces nothing but can fail.
class [[nodiscard]] Status {
 public:
  Status() = default;
  Status(Error error) : error_(std::move(error)), ok_(false) {}  // NOLINT

  [[nodiscard]] bool ok() const { return ok_; }
  explicit operator bool() const { return ok_; }
  [[nodiscard]] const Error& error() const {
    AERIE_CHECK(!ok_, "the error of a Status that is ok");
    return error_;
  }

 private:
  Error error_;
  bool ok_ = true;
};

}  // namespace aerie
