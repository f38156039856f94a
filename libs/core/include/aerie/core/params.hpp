#pragma once
/// Strict YAML parameter loading (docs/architecture.md, "Parameters").
///
/// A `params::Reader` walks one YAML map. Every accessor names a key and the
/// type and range it expects; `finish()` then rejects any key nobody asked for.
/// Every problem -- unreadable file, YAML syntax, missing key, unknown key,
/// wrong type, value out of range -- becomes one `ConfigError` whose message
/// names the file, the line and the dotted key, e.g.
///
///   config/vehicles/pelican.yaml:7: limits.max_speed_mps: expected a number > 0, got -2
///
/// Parameter structs follow one pattern: `static Result<X> X::load(...)` or a
/// `X read_x(params::Reader&)` that reads every field and calls `finish()`.
/// Readers throw internally; public loaders catch `ConfigError` at their
/// boundary and return `Result` (see `params::load`).

#include <cstdint>
#include <functional>
#include <initializer_list>
#include <limits>
#include <memory>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "aerie/core/result.hpp"

namespace YAML {
class Node;
}

namespace aerie::params {

/// The one exception of the parameter layer; its message is user-ready.
class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// An allowed interval for a number, with open or closed ends.
struct Bounds {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false;
  bool hi_open = false;

  [[nodiscard]] static Bounds any() { return {}; }
  [[nodiscard]] static Bounds positive() { return {0.0, kInf, true, false}; }
  [[nodiscard]] static Bounds non_negative() { return {0.0, kInf, false, false}; }
  [[nodiscard]] static Bounds at_least(double lo) { return {lo, kInf, false, false}; }
  [[nodiscard]] static Bounds closed(double lo, double hi) { return {lo, hi, false, false}; }
  /// (lo, hi]
  [[nodiscard]] static Bounds open_closed(double lo, double hi) { return {lo, hi, true, false}; }

  [[nodiscard]] bool contains(double v) const;
  /// Human-readable form: "> 0", ">= 0.5", "in [0, 1]".
  [[nodiscard]] std::string describe() const;

  static constexpr double kInf = std::numeric_limits<double>::infinity();
};

struct Source;

/// A view of one YAML map with strict, typed, self-describing accessors.
class Reader {
 public:
  /// The largest configuration file read (the largest shipped is a few kB).
  static constexpr size_t kMaxFileBytes = size_t{1} << 20;
  /// Parses a YAML file whose top level must be a map: at most
  /// kMaxFileBytes, text, not a directory.
  [[nodiscard]] static Reader from_file(const std::string& path);
  /// The text of such a file, unparsed (throws ConfigError naming the path).
  [[nodiscard]] static std::string read_text_file(const std::string& path,
                                                  std::string_view kind = "a YAML file",
                                                  size_t max_bytes = kMaxFileBytes);
  /// Parses YAML text; `source_name` stands in for the file name in messages.
  [[nodiscard]] static Reader from_string(std::string_view text, std::string source_name);

  Reader(const Reader&);
  Reader& operator=(const Reader&);
  Reader(Reader&&) noexcept;
  Reader& operator=(Reader&&) noexcept;
  ~Reader();

  [[nodiscard]] bool has(std::string_view key) const;

  [[nodiscard]] double number(std::string_view key, Bounds b = Bounds::any()) const;
  [[nodiscard]] double number_or(std::string_view key, double fallback,
                                 Bounds b = Bounds::any()) const;
  /// A number that may be absent.
  [[nodiscard]] std::optional<double> optional_number(std::string_view key,
                                                      Bounds b = Bounds::any()) const;
  [[nodiscard]] int64_t integer(std::string_view key, Bounds b = Bounds::any()) const;
  [[nodiscard]] int64_t integer_or(std::string_view key, int64_t fallback,
                                   Bounds b = Bounds::any()) const;
  [[nodiscard]] bool boolean(std::string_view key) const;
  [[nodiscard]] bool boolean_or(std::string_view key, bool fallback) const;
  [[nodiscard]] std::string text(std::string_view key) const;
  [[nodiscard]] std::string text_or(std::string_view key, std::string fallback) const;
  [[nodiscard]] std::optional<std::string> optional_text(std::string_view key) const;
  /// A string that must be one of `options`.
  [[nodiscard]] std::string choice(std::string_view key,
                                   std::initializer_list<std::string_view> options) const;
  [[nodiscard]] std::string choice_or(std::string_view key, std::string fallback,
                                      std::initializer_list<std::string_view> options) const;
  /// A list of exactly `count` numbers, each within `b`.
  [[nodiscard]] std::vector<double> numbers(std::string_view key, size_t count,
                                            Bounds b = Bounds::any()) const;
  /// A list of any length (at least `min_count`) of numbers within `b`.
  [[nodiscard]] std::vector<double> number_list(std::string_view key, size_t min_count = 0,
                                                Bounds b = Bounds::any()) const;

  /// A rows x cols matrix written as a list of rows, returned row-major.
  [[nodiscard]] std::vector<double> matrix(std::string_view key, size_t rows, size_t cols) const;
  /// A list of `min_rows` to `max_rows` rows of `cols` numbers each, row
  /// after row (e.g. polygon vertices [[x, y], ...]).
  [[nodiscard]] std::vector<double> rows(std::string_view key, size_t cols, size_t min_rows,
                                         size_t max_rows, Bounds b = Bounds::any()) const;

  /// A list of at least `min_count` scalars (numbers, text or booleans), each
  /// as written: the values of a campaign's sweep, passed on as overrides.
  [[nodiscard]] std::vector<std::string> scalar_list(std::string_view key,
                                                     size_t min_count = 0) const;
  /// The keys of this map in the file's order, for maps whose keys are data
  /// (a campaign's `set` and `sweep`); they still count as unread until an
  /// accessor asks for them.
  [[nodiscard]] std::vector<std::string> keys() const;

  /// A nested map. Its keys must be read and `finish()`ed by the caller.
  [[nodiscard]] Reader section(std::string_view key) const;
  [[nodiscard]] std::optional<Reader> optional_section(std::string_view key) const;
  /// A list of maps, each with at least `min_count` entries overall.
  [[nodiscard]] std::vector<Reader> list(std::string_view key, size_t min_count = 0) const;
  /// A list of maps that may be absent (empty then).
  [[nodiscard]] std::vector<Reader> optional_list(std::string_view key) const;

  /// Throws `ConfigError` for the first key of this map that no accessor asked for.
  void finish() const;

  /// Reports a problem with the value of `key` (e.g. a cross-field check).
  [[noreturn]] void fail(std::string_view key, std::string_view message) const;
  /// Reports a problem with this map as a whole.
  [[noreturn]] void fail(std::string_view message) const;

  /// True when `key` of this map was set by an override rather than the file.
  [[nodiscard]] bool overridden(std::string_view key) const;

  /// The file (or source name) this reader came from.
  [[nodiscard]] const std::string& source_name() const;
  /// The line this map starts on.
  [[nodiscard]] int line() const { return line_; }
  /// Dotted path of this map from the document root ("" for the root).
  [[nodiscard]] const std::string& path() const { return path_; }

  /// Applies one `KEY=VALUE` override (dotted key, YAML value) to this map before
  /// it is read; the key is then checked as strictly as the file's own keys and
  /// messages about it name `--set KEY`. Throws `ConfigError` for a malformed
  /// assignment.
  void apply_override(std::string_view assignment);

  /// The document as YAML text (after overrides), for recording the effective
  /// configuration of a run.
  [[nodiscard]] std::string dump() const;

 private:
  Reader(std::shared_ptr<Source> src, std::unique_ptr<YAML::Node> node, std::string path, int line);
  [[nodiscard]] std::string full_key(std::string_view key) const;
  [[nodiscard]] std::string location(std::string_view key) const;
  [[nodiscard]] YAML::Node child(std::string_view key) const;
  [[nodiscard]] int key_line(std::string_view key) const;
  [[nodiscard]] std::vector<double> read_rows(std::string_view key, size_t min_rows,
                                              size_t max_rows, size_t cols, Bounds b,
                                              const std::string& what) const;
  [[nodiscard]] std::vector<double> read_numbers(std::string_view key, size_t min_count,
                                                 size_t max_count, Bounds b,
                                                 const std::string& what) const;
  [[nodiscard]] YAML::Node required_child(std::string_view key) const;
  [[noreturn]] void type_error(std::string_view key, std::string_view expected) const;

  std::shared_ptr<Source> src_;
  std::unique_ptr<YAML::Node> node_;
  std::string path_;
  int line_ = 1;
  std::shared_ptr<std::set<std::string>> used_;
};

/// Runs `read` on a reader of `path` (after applying `overrides`) and turns any
/// `ConfigError` into an `Error`.
template <class T>
[[nodiscard]] Result<T> load(const std::string& path, const std::function<T(Reader&)>& read,
                             const std::vector<std::string>& overrides = {}) {
  try {
    Reader r = Reader::from_file(path);
    for (const auto& o : overrides) r.apply_override(o);
    return read(r);
  } catch (const ConfigError& e) {
    return Error{e.what()};
  }
}

}  // namespace aerie::params
