#include "aerie/recording/csv_export.hpp"

#include <cerrno>
#include <charconv>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <vector>

#include "aerie/core/text.hpp"
#include "aerie/mcap/reader.hpp"
#include "messages.hpp"

namespace aerie::recording {
namespace fs = std::filesystem;
using json = nlohmann::ordered_json;  // columns in the order the message has them

namespace {

// A field that names a file beside the CSV rather than a value.
bool is_image_data(const std::string& schema, const std::string& path) {
  return schema == "foxglove.CompressedImage" && path == "data";
}

std::string number_text(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

/// The deepest nesting a message may have (the recording's go 6 deep).
constexpr int kMaxDepth = 32;

// Every leaf of `j` by its dotted path, as CSV text; false when `j` nests
// deeper than kMaxDepth.
bool flatten(const json& j, const std::string& path,
             std::vector<std::pair<std::string, std::string>>& out, int depth = 0) {
  if (depth > kMaxDepth) return false;
  const auto child = [&](const std::string& k) { return path.empty() ? k : path + "." + k; };
  switch (j.type()) {
    case json::value_t::object:
      for (const auto& [k, v] : j.items())
        if (!flatten(v, child(k), out, depth + 1)) return false;
      return true;
    case json::value_t::array:
      for (size_t i = 0; i < j.size(); ++i)
        if (!flatten(j[i], child(std::to_string(i)), out, depth + 1)) return false;
      return true;
    case json::value_t::string:
      out.emplace_back(path, j.get<std::string>());
      return true;
    case json::value_t::boolean:
      out.emplace_back(path, j.get<bool>() ? "true" : "false");
      return true;
    case json::value_t::number_integer:
      out.emplace_back(path, std::to_string(j.get<int64_t>()));
      return true;
    case json::value_t::number_unsigned:
      out.emplace_back(path, std::to_string(j.get<uint64_t>()));
      return true;
    case json::value_t::number_float:
      out.emplace_back(path, number_text(j.get<double>()));
      return true;
    default:
      out.emplace_back(path, "");
      return true;  // null
  }
}

struct Topic {
  std::string name, schema, encoding, file;
  std::vector<std::string> columns;  // after log_time_s
  std::map<std::string, size_t> index;
  std::unique_ptr<std::ofstream> out;
  uint64_t rows = 0;
};

class Exporter {
 public:
  Exporter(std::string path, fs::path dir) : path_(std::move(path)), dir_(std::move(dir)) {}
  Result<ExportTally> run();

 private:
  Status pass(bool write);
  Status row(Topic& t, const mcap::Message& m, bool write);
  std::string path_;
  fs::path dir_;
  std::map<uint16_t, std::string> schema_names_;
  std::map<uint16_t, Topic> topics_;
  ExportTally tally_;
  std::optional<Error> error_;
};

Result<ExportTally> Exporter::run() {
  // Two passes: the first finds every channel's columns, the second writes.
  if (Status st = pass(false); !st) return st.error();
  std::error_code ec;
  fs::create_directories(dir_, ec);
  if (ec) return Error{dir_.string() + ": cannot create it (" + ec.message() + ")"};
  std::set<std::string> names;
  for (auto& [id, t] : topics_) {
    t.file = csv_name(t.name);
    if (t.file.empty()) t.file = std::string("channel_").append(std::to_string(id));
    if (!names.insert(t.file).second) t.file.append("_").append(std::to_string(id));
    t.out = std::make_unique<std::ofstream>(dir_ / (t.file + ".csv"),
                                            std::ios::binary | std::ios::trunc);
    if (!*t.out) return Error{(dir_ / (t.file + ".csv")).string() + ": cannot create it"};
    *t.out << "log_time_s";
    for (const std::string& c : t.columns) *t.out << ',' << csv_field(c);
    *t.out << '\n';
  }
  if (Status st = pass(true); !st) return st.error();
  for (auto& [id, t] : topics_) {
    t.out->flush();
    if (!*t.out) return Error{(dir_ / (t.file + ".csv")).string() + ": cannot write it"};
    tally_.rows[t.name] = t.rows;
  }
  return tally_;
}

Status Exporter::pass(bool write) {
  mcap::ReadHandlers h;
  h.schema = [&](const mcap::Schema& s) { schema_names_[s.id] = s.name; };
  h.channel = [&](const mcap::Channel& c) {
    if (write) return;
    Topic& t = topics_[c.id];
    t.name = c.topic;
    t.encoding = c.message_encoding;
    t.schema = schema_names_.count(c.schema_id) ? schema_names_[c.schema_id] : "";
  };
  h.message = [&](const mcap::Message& m) {
    if (error_) return;
    if (Status st = row(topics_[m.channel_id], m, write); !st) error_ = st.error();
  };
  auto r = mcap::read_file(path_, h);
  if (!r) return r.error();
  if (error_) return *error_;
  tally_.finished = r->finished;
  return {};
}

Status Exporter::row(Topic& t, const mcap::Message& m, bool write) {
  const double log_time_s = static_cast<double>(m.log_time) * 1e-9;
  if (t.encoding != "json")
    return Error{path_ + ": channel " + t.name + " is encoded as '" + t.encoding +
                 "' (only json is exported)"};
  json j = json::parse(m.data.begin(), m.data.end(), nullptr, false);
  if (j.is_discarded() || !j.is_object())
    return Error{path_ + ": channel " + t.name + ": the message at " + number_text(log_time_s) +
                 " s is not a JSON object"};
  std::vector<std::pair<std::string, std::string>> leaves;
  if (!flatten(j, "", leaves))
    return Error{path_ + ": channel " + t.name + ": the message at " + number_text(log_time_s) +
                 " s nests deeper than " + std::to_string(kMaxDepth) + " levels"};
  if (!write) {
    for (const auto& [k, v] : leaves) {
      if (t.index.emplace(k, t.columns.size()).second) t.columns.push_back(k);
    }
    return {};
  }
  std::vector<std::string> cells(t.columns.size());
  for (auto& [k, v] : leaves) {
    const auto it = t.index.find(k);
    if (it == t.index.end()) continue;
    if (is_image_data(t.schema, k)) {
      const std::string format = j.value("format", "bin");
      const fs::path folder = dir_ / t.file;
      const std::string name = std::to_string(m.log_time) + "." + csv_name(format);
      std::error_code ec;
      fs::create_directories(folder, ec);
      std::vector<uint8_t> bytes;
      if (!detail::decode_base64(v, bytes))
        return Error{path_ + ": channel " + t.name + ": the image at " + number_text(log_time_s) +
                     " s is not base64"};
      std::ofstream img(folder / name, std::ios::binary | std::ios::trunc);
      img.write(reinterpret_cast<const char*>(bytes.data()),
                static_cast<std::streamsize>(bytes.size()));
      if (!img) return Error{(folder / name).string() + ": cannot write it"};
      ++tally_.images;
      v = t.file + "/" + name;
    }
    cells[it->second] = std::move(v);
  }
  std::string line = number_text(log_time_s);
  for (const std::string& c : cells) line.append(",").append(csv_field(c));
  line += '\n';
  *t.out << line;
  ++t.rows;
  return {};
}

}  // namespace

std::string csv_name(const std::string& topic) {
  std::string s;
  for (const char c : topic) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '-' || c == '_';
    s += ok ? c : '_';
  }
  const size_t first = s.find_first_not_of('_');
  return first == std::string::npos ? "" : s.substr(first);
}

Result<ExportTally> export_csv(const std::string& mcap_path, const std::string& dir) {
  Exporter e(mcap_path, dir);
  return e.run();
}

}  // namespace aerie::recording
