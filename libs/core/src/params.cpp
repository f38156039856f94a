#include "aerie/core/params.hpp"

#include <yaml-cpp/yaml.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "aerie/core/text.hpp"

namespace aerie::params {

struct Source {
  std::string name;
  std::set<std::string> overridden;  // dotted keys set or created by --set
};

namespace {

std::string format_number(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

std::string describe_value(const YAML::Node& n) {
  if (!n.IsDefined() || n.IsNull()) return "nothing";
  if (n.IsMap()) return "a section";
  if (n.IsSequence()) return "a list";
  return "'" + printable(n.Scalar()) + "'";
}

int line_of(const YAML::Node& n, int fallback) {
  if (!n.IsDefined()) return fallback;
  const YAML::Mark m = n.Mark();
  return m.is_null() ? fallback : m.line + 1;
}

bool valid_key_segment(std::string_view s) {
  if (s.empty()) return false;
  for (const char c : s) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '_' || c == '-';
    if (!ok) return false;
  }
  return true;
}

void check_no_duplicate_keys(const YAML::Node& map, const std::string& source,
                             const std::string& path) {
  std::set<std::string> seen;
  for (const auto& kv : map) {
    if (!kv.first.IsScalar()) continue;
    const std::string k = kv.first.Scalar();
    if (!seen.insert(k).second) {
      const std::string full = path.empty() ? k : path + "." + k;
      throw ConfigError(source + ":" + std::to_string(line_of(kv.first, 1)) + ": " + full +
                        ": key appears twice");
    }
  }
}

}  // namespace

bool Bounds::contains(double v) const {
  if (std::isnan(v)) return false;
  const bool above = lo_open ? v > lo : v >= lo;
  const bool below = hi_open ? v < hi : v <= hi;
  return above && below;
}

std::string Bounds::describe() const {
  const bool has_lo = std::isfinite(lo);
  const bool has_hi = std::isfinite(hi);
  if (has_lo && has_hi) {
    return std::string("in ") + (lo_open ? "(" : "[") + format_number(lo) + ", " +
           format_number(hi) + (hi_open ? ")" : "]");
  }
  if (has_lo) return std::string(lo_open ? "> " : ">= ") + format_number(lo);
  if (has_hi) return std::string(hi_open ? "< " : "<= ") + format_number(hi);
  return "finite";
}

Reader::Reader(std::shared_ptr<Source> src, std::unique_ptr<YAML::Node> node, std::string path,
               int line)
    : src_(std::move(src)),
      node_(std::move(node)),
      path_(std::move(path)),
      line_(line),
      used_(std::make_shared<std::set<std::string>>()) {
  if (node_->IsMap()) check_no_duplicate_keys(*node_, src_->name, path_);
}

Reader::Reader(const Reader& o)
    : src_(o.src_),
      node_(std::make_unique<YAML::Node>(*o.node_)),
      path_(o.path_),
      line_(o.line_),
      used_(o.used_) {}

Reader& Reader::operator=(const Reader& o) {
  if (this != &o) {
    src_ = o.src_;
    node_ = std::make_unique<YAML::Node>(*o.node_);
    path_ = o.path_;
    line_ = o.line_;
    used_ = o.used_;
  }
  return *this;
}

Reader::Reader(Reader&&) noexcept = default;
Reader& Reader::operator=(Reader&&) noexcept = default;
Reader::~Reader() = default;

Reader Reader::from_string(std::string_view text, std::string source_name) {
  auto src = std::make_shared<Source>();
  src->name = std::move(source_name);
  YAML::Node root;
  try {
    root = YAML::Load(std::string(text));
  } catch (const YAML::Exception& e) {
    throw ConfigError(src->name + ":" + std::to_string(e.mark.line + 1) +
                      ": not valid YAML: " + e.msg);
  }
  if (!root.IsMap()) {
    throw ConfigError(src->name + ":1: expected a YAML map of keys at the top level, got " +
                      describe_value(root));
  }
  return Reader(src, std::make_unique<YAML::Node>(root), "", 1);
}

std::string Reader::read_text_file(const std::string& path, std::string_view kind,
                                   size_t max_bytes) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    throw ConfigError(path + ": is a directory, expected " + std::string(kind));
  }
  errno = 0;
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    const int err = errno;
    throw ConfigError(path + ": cannot open the file for reading" +
                      (err != 0 ? " (" + std::string(std::strerror(err)) + ")" : ""));
  }
  // At most max_bytes and one more byte are read, whatever the path names
  // (/dev/zero, a video): a longer file is refused, not read whole.
  std::string text(max_bytes + 1, '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  if (in.bad()) throw ConfigError(path + ": read error");
  text.resize(static_cast<size_t>(in.gcount()));
  if (text.size() > max_bytes) {
    throw ConfigError(path + ": larger than " + std::to_string(max_bytes >> 20) +
                      " MiB, expected " + std::string(kind));
  }
  if (text.find('\0') != std::string::npos) {
    throw ConfigError(path + ": holds NUL bytes, expected " + std::string(kind));
  }
  return text;
}

Reader Reader::from_file(const std::string& path) {
  return from_string(read_text_file(path), path);
}

std::string Reader::full_key(std::string_view key) const {
  return path_.empty() ? std::string(key) : path_ + "." + std::string(key);
}

std::string Reader::location(std::string_view key) const {
  const std::string full = full_key(key);
  if (src_->overridden.count(full) != 0) return "--set " + full;
  const int line = key.empty() ? line_ : key_line(key);
  return src_->name + ":" + std::to_string(line) + (full.empty() ? "" : ": " + full);
}

int Reader::key_line(std::string_view key) const {
  for (const auto& kv : *node_) {
    if (kv.first.IsScalar() && kv.first.Scalar() == key) return line_of(kv.first, line_);
  }
  return line_;
}

YAML::Node Reader::child(std::string_view key) const {
  const YAML::Node& map = *node_;
  return map[std::string(key)];
}

YAML::Node Reader::required_child(std::string_view key) const {
  used_->insert(std::string(key));
  YAML::Node n = child(key);
  if (!n.IsDefined()) {
    const std::string where = path_.empty() ? std::string("the top level") : "'" + path_ + "'";
    throw ConfigError(src_->name + ":" + std::to_string(line_) + ": missing required key '" +
                      full_key(key) + "' in " + where);
  }
  return n;
}

void Reader::fail(std::string_view key, std::string_view message) const {
  throw ConfigError(location(key) + ": " + std::string(message));
}

void Reader::fail(std::string_view message) const {
  throw ConfigError(location("") + ": " + std::string(message));
}

void Reader::type_error(std::string_view key, std::string_view expected) const {
  fail(key, "expected " + std::string(expected) + ", got " + describe_value(child(key)));
}

bool Reader::has(std::string_view key) const {
  return child(key).IsDefined();
}

double Reader::number(std::string_view key, Bounds b) const {
  const YAML::Node n = required_child(key);
  double v = 0.0;
  if (!n.IsScalar() || !YAML::convert<double>::decode(n, v) || !std::isfinite(v)) {
    type_error(key, "a number");
  }
  if (!b.contains(v)) type_error(key, "a number " + b.describe());
  return v;
}

double Reader::number_or(std::string_view key, double fallback, Bounds b) const {
  used_->insert(std::string(key));
  return has(key) ? number(key, b) : fallback;
}

std::optional<double> Reader::optional_number(std::string_view key, Bounds b) const {
  used_->insert(std::string(key));
  if (!has(key)) return std::nullopt;
  return number(key, b);
}

int64_t Reader::integer(std::string_view key, Bounds b) const {
  const YAML::Node n = required_child(key);
  int64_t v = 0;
  if (!n.IsScalar() || !YAML::convert<int64_t>::decode(n, v)) type_error(key, "an integer");
  if (!b.contains(static_cast<double>(v))) type_error(key, "an integer " + b.describe());
  return v;
}

int64_t Reader::integer_or(std::string_view key, int64_t fallback, Bounds b) const {
  used_->insert(std::string(key));
  return has(key) ? integer(key, b) : fallback;
}

bool Reader::boolean(std::string_view key) const {
  const YAML::Node n = required_child(key);
  bool v = false;
  if (!n.IsScalar() || !YAML::convert<bool>::decode(n, v)) type_error(key, "true or false");
  return v;
}

bool Reader::boolean_or(std::string_view key, bool fallback) const {
  used_->insert(std::string(key));
  return has(key) ? boolean(key) : fallback;
}

std::string Reader::text(std::string_view key) const {
  const YAML::Node n = required_child(key);
  if (!n.IsScalar()) type_error(key, "a text value");
  return n.Scalar();
}

std::string Reader::text_or(std::string_view key, std::string fallback) const {
  used_->insert(std::string(key));
  return has(key) ? text(key) : fallback;
}

std::optional<std::string> Reader::optional_text(std::string_view key) const {
  used_->insert(std::string(key));
  if (!has(key)) return std::nullopt;
  return text(key);
}

std::string Reader::choice(std::string_view key,
                           std::initializer_list<std::string_view> options) const {
  const YAML::Node n = required_child(key);
  std::string list;
  for (const auto o : options) {
    if (n.IsScalar() && n.Scalar() == o) return n.Scalar();
    list += (list.empty() ? "" : ", ") + std::string(o);
  }
  type_error(key, "one of " + list);
}

std::string Reader::choice_or(std::string_view key, std::string fallback,
                              std::initializer_list<std::string_view> options) const {
  used_->insert(std::string(key));
  return has(key) ? choice(key, options) : fallback;
}

std::vector<double> Reader::read_numbers(std::string_view key, size_t min_count, size_t max_count,
                                         Bounds b, const std::string& what) const {
  const YAML::Node n = required_child(key);
  if (!n.IsSequence() || n.size() < min_count || n.size() > max_count) type_error(key, what);
  std::vector<double> out;
  out.reserve(n.size());
  for (const auto& item : n) {
    double v = 0.0;
    if (!item.IsScalar() || !YAML::convert<double>::decode(item, v) || !std::isfinite(v)) {
      type_error(key, what);
    }
    if (!b.contains(v))
      fail(key, "expected numbers " + b.describe() + ", got '" + printable(item.Scalar()) + "'");
    out.push_back(v);
  }
  return out;
}

std::vector<double> Reader::number_list(std::string_view key, size_t min_count, Bounds b) const {
  return read_numbers(key, min_count, std::numeric_limits<size_t>::max(), b,
                      "a list of at least " + std::to_string(min_count) + " numbers");
}

std::vector<double> Reader::numbers(std::string_view key, size_t count, Bounds b) const {
  return read_numbers(key, count, count, b, "a list of " + std::to_string(count) + " numbers");
}

std::vector<double> Reader::matrix(std::string_view key, size_t rows, size_t cols) const {
  return read_rows(key, rows, rows, cols, Bounds::any(),
                   "a " + std::to_string(rows) + "x" + std::to_string(cols) +
                       " matrix (a list of " + std::to_string(rows) + " rows of " +
                       std::to_string(cols) + " numbers)");
}

std::vector<double> Reader::rows(std::string_view key, size_t cols, size_t min_rows,
                                 size_t max_rows, Bounds b) const {
  return read_rows(key, min_rows, max_rows, cols, b,
                   "a list of " + std::to_string(min_rows) + " to " + std::to_string(max_rows) +
                       " rows of " + std::to_string(cols) + " numbers");
}

std::vector<double> Reader::read_rows(std::string_view key, size_t min_rows, size_t max_rows,
                                      size_t cols, Bounds b, const std::string& what) const {
  const YAML::Node n = required_child(key);
  if (!n.IsSequence() || n.size() < min_rows || n.size() > max_rows) type_error(key, what);
  std::vector<double> out;
  out.reserve(n.size() * cols);
  for (const auto& row : n) {
    if (!row.IsSequence() || row.size() != cols) type_error(key, what);
    for (const auto& item : row) {
      double v = 0.0;
      if (!item.IsScalar() || !YAML::convert<double>::decode(item, v) || !std::isfinite(v)) {
        type_error(key, what);
      }
      if (!b.contains(v)) {
        fail(key, "expected numbers " + b.describe() + ", got '" + printable(item.Scalar()) + "'");
      }
      out.push_back(v);
    }
  }
  return out;
}

Reader Reader::section(std::string_view key) const {
  const YAML::Node n = required_child(key);
  if (!n.IsMap()) type_error(key, "a section (a map of keys)");
  const int line = line_of(n, line_);
  return Reader(src_, std::make_unique<YAML::Node>(n), full_key(key), line);
}

std::optional<Reader> Reader::optional_section(std::string_view key) const {
  used_->insert(std::string(key));
  if (!has(key)) return std::nullopt;
  return section(key);
}

std::vector<std::string> Reader::scalar_list(std::string_view key, size_t min_count) const {
  const YAML::Node n = required_child(key);
  if (!n.IsSequence()) type_error(key, "a list");
  if (n.size() < min_count) {
    fail(key, "expected at least " + std::to_string(min_count) + " values, got " +
                  std::to_string(n.size()));
  }
  std::vector<std::string> out;
  out.reserve(n.size());
  size_t i = 0;
  for (const auto& item : n) {
    if (!item.IsScalar()) {
      throw ConfigError(src_->name + ":" + std::to_string(line_of(item, line_)) + ": " +
                        full_key(key) + "[" + std::to_string(i) +
                        "]: expected a number, a text or true/false, got " + describe_value(item));
    }
    out.push_back(item.Scalar());
    ++i;
  }
  return out;
}

std::vector<std::string> Reader::keys() const {
  std::vector<std::string> out;
  for (const auto& kv : *node_) out.push_back(kv.first.Scalar());
  return out;
}

std::vector<Reader> Reader::list(std::string_view key, size_t min_count) const {
  const YAML::Node n = required_child(key);
  if (!n.IsSequence()) type_error(key, "a list");
  if (n.size() < min_count) {
    fail(key, "expected at least " + std::to_string(min_count) + " entries, got " +
                  std::to_string(n.size()));
  }
  std::vector<Reader> out;
  out.reserve(n.size());
  size_t i = 0;
  for (const auto& item : n) {
    const std::string item_path = full_key(key) + "[" + std::to_string(i) + "]";
    if (!item.IsMap()) {
      throw ConfigError(src_->name + ":" + std::to_string(line_of(item, line_)) + ": " + item_path +
                        ": expected a map of keys, got " + describe_value(item));
    }
    out.push_back(
        Reader(src_, std::make_unique<YAML::Node>(item), item_path, line_of(item, line_)));
    ++i;
  }
  return out;
}

std::vector<Reader> Reader::optional_list(std::string_view key) const {
  used_->insert(std::string(key));
  if (!has(key)) return {};
  return list(key);
}

void Reader::finish() const {
  for (const auto& kv : *node_) {
    const std::string k = kv.first.Scalar();
    if (used_->count(k) != 0) continue;
    std::string known;
    for (const auto& u : *used_) known += (known.empty() ? "" : ", ") + u;
    const std::string full = full_key(printable(k));
    const std::string where =
        src_->overridden.count(full) != 0
            ? "--set " + full
            : src_->name + ":" + std::to_string(line_of(kv.first, line_)) + ": " + full;
    throw ConfigError(where + ": unknown key" +
                      (known.empty() ? std::string() : " (expected one of: " + known + ")"));
  }
}

const std::string& Reader::source_name() const {
  return src_->name;
}

bool Reader::overridden(std::string_view key) const {
  return src_->overridden.count(full_key(key)) != 0;
}

void Reader::apply_override(std::string_view assignment) {
  const auto eq = assignment.find('=');
  const std::string shown(assignment);
  if (eq == std::string_view::npos || eq == 0) {
    throw ConfigError("--set " + shown + ": expected KEY=VALUE with a dotted KEY");
  }
  const std::string key(assignment.substr(0, eq));
  const std::string value_text(assignment.substr(eq + 1));

  std::vector<std::string> segments;
  std::stringstream ks(key);
  for (std::string seg; std::getline(ks, seg, '.');) segments.push_back(seg);
  if (segments.empty() || key.back() == '.') {
    throw ConfigError("--set " + shown + ": KEY must be dotted names such as wind.mean_kmh");
  }
  for (const auto& s : segments) {
    if (!valid_key_segment(s)) {
      throw ConfigError("--set " + shown + ": KEY must be dotted names such as wind.mean_kmh");
    }
  }
  YAML::Node value;
  try {
    value = YAML::Load(value_text);
  } catch (const YAML::Exception& e) {
    throw ConfigError("--set " + shown + ": VALUE is not valid YAML (" + e.msg + ")");
  }
  if (!value.IsDefined() || value.IsNull()) {
    throw ConfigError("--set " + shown + ": VALUE is empty");
  }

  YAML::Node cur = *node_;
  std::string prefix = path_;
  for (size_t i = 0; i + 1 < segments.size(); ++i) {
    prefix = prefix.empty() ? segments[i] : prefix + "." + segments[i];
    YAML::Node next = cur[segments[i]];
    if (!next.IsDefined() || next.IsNull()) {
      next = YAML::Node(YAML::NodeType::Map);
      cur[segments[i]] = next;
      src_->overridden.insert(prefix);
    } else if (!next.IsMap()) {
      throw ConfigError("--set " + shown + ": '" + prefix + "' is a value, not a section");
    }
    cur.reset(next);
  }
  cur[segments.back()] = value;
  src_->overridden.insert(prefix.empty() ? segments.back() : prefix + "." + segments.back());
}

std::string Reader::dump() const {
  YAML::Emitter out;
  out << *node_;
  return std::string(out.c_str()) + "\n";
}

}  // namespace aerie::params
