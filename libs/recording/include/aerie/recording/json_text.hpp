#pragma once
/// JSON text written straight into a string, for the recording's messages
/// (RFC 8259): numbers by std::to_chars, the shortest text that reads back
/// to the same double, so a recorded pose is the simulator's bit for bit.
/// A value that is not finite has no JSON number; it is written as null.
///
///   Json j;
///   j.begin().key("x").number(1.5).key("ids").begin_array().number(3).end().end();
///   j.text() == R"({"x":1.5,"ids":[3]})"

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace aerie::recording {

class Json {
 public:
  Json& begin();        ///< an object
  Json& begin_array();  ///< an array
  Json& end();          ///< the innermost open object or array
  Json& key(std::string_view k);
  Json& number(double v);
  Json& integer(int64_t v);
  Json& boolean(bool v);
  Json& string(std::string_view s);
  /// Text already in JSON (a value written elsewhere), as it is.
  Json& raw(std::string_view json);

  [[nodiscard]] const std::string& text() const { return out_; }
  [[nodiscard]] std::string take() { return std::move(out_); }
  void clear() {
    out_.clear();
    first_.clear();
    closers_.clear();
    after_key_ = false;
  }

 private:
  void separate();
  std::string out_;
  std::vector<bool> first_;    ///< per open container: nothing in it yet
  std::vector<char> closers_;  ///< per open container: the bracket that closes it
  bool after_key_ = false;
};

/// `s` with JSON's escapes (quotes, backslashes, control characters), quoted.
void append_json_string(std::string& out, std::string_view s);

}  // namespace aerie::recording
