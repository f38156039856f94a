#pragma once
// Checked reads of a JSON object that came from the network: each field is
// required, of its type and within its range, or the read fails with one
// sentence naming the field.

#include <cmath>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <string_view>

namespace aerie::station::detail {

struct FieldError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class JsonFields {
 public:
  /// Parses `text`, which must be one JSON object (throws FieldError).
  explicit JsonFields(std::string_view text) {
    j_ = nlohmann::json::parse(text, nullptr, false);
    if (j_.is_discarded()) throw FieldError("the body is not valid JSON");
    if (!j_.is_object()) throw FieldError("the body must be a JSON object");
  }
  [[nodiscard]] double number(const char* key, double lo, double hi) const {
    const auto& v = at(key);
    if (!v.is_number()) throw FieldError(std::string("'") + key + "' must be a number");
    const double x = v.get<double>();
    if (!std::isfinite(x) || x < lo || x > hi) {
      throw FieldError(std::string("'") + key + "' must be within [" + fmt(lo) + ", " + fmt(hi) +
                       "]");
    }
    return x;
  }
  [[nodiscard]] int integer(const char* key, int lo, int hi) const {
    const double x = number(key, lo, hi);
    if (x != std::floor(x)) throw FieldError(std::string("'") + key + "' must be a whole number");
    return static_cast<int>(x);
  }
  [[nodiscard]] std::string text(const char* key, size_t max_len) const {
    const auto& v = at(key);
    if (!v.is_string()) throw FieldError(std::string("'") + key + "' must be a string");
    std::string s = v.get<std::string>();
    if (s.size() > max_len) {
      throw FieldError(std::string("'") + key + "' is longer than " + std::to_string(max_len) +
                       " characters");
    }
    for (unsigned char c : s) {
      if (c < 0x20) throw FieldError(std::string("'") + key + "' holds a control character");
    }
    return s;
  }

 private:
  [[nodiscard]] const nlohmann::json& at(const char* key) const {
    const auto it = j_.find(key);
    if (it == j_.end()) throw FieldError(std::string("missing field '") + key + "'");
    return *it;
  }
  static std::string fmt(double x) {
    nlohmann::json j = x;
    return j.dump();
  }
  nlohmann::json j_;
};

}  // namespace aerie::station::detail
