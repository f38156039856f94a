#include "aerie/campaign/run_results.hpp"

#include <charconv>
#include <fstream>
#include <nlohmann/json.hpp>

namespace aerie::campaign {

namespace fs = std::filesystem;

Result<std::string> read_text_file(const fs::path& file, std::uintmax_t max_bytes) {
  std::error_code ec;
  const auto size = fs::file_size(file, ec);
  if (ec) return Error{file.string() + ": cannot read it: " + ec.message()};
  if (size > max_bytes) {
    return Error{file.string() + ": larger than " + std::to_string(max_bytes) +
                 " bytes; not the file expected"};
  }
  std::ifstream in(file, std::ios::binary);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (!in.good() && !in.eof()) return Error{file.string() + ": cannot read it"};
  return text;
}

std::optional<double> parse_number(std::string_view field) {
  double v = 0.0;
  const auto [end, ec] = std::from_chars(field.data(), field.data() + field.size(), v);
  if (field.empty() || ec != std::errc() || end != field.data() + field.size()) return std::nullopt;
  return v;
}

int CsvTable::column(std::string_view name) const {
  for (size_t i = 0; i < header.size(); ++i) {
    if (header[i] == name) return static_cast<int>(i);
  }
  return -1;
}

Result<CsvTable> parse_csv(std::string_view text, const std::string& name) {
  std::vector<std::vector<std::string>> records;
  std::vector<std::string> record;
  std::string field;
  bool quoted = false, field_started = false;
  size_t line = 1;
  for (size_t i = 0; i < text.size(); ++i) {
    const char ch = text[i];
    if (quoted) {
      if (ch == '"' && i + 1 < text.size() && text[i + 1] == '"') {
        field += '"';
        ++i;
      } else if (ch == '"') {
        quoted = false;
      } else {
        if (ch == '\n') ++line;
        field += ch;
      }
    } else if (ch == '"' && !field_started) {
      quoted = field_started = true;
    } else if (ch == ',') {
      record.push_back(std::move(field));
      field.clear();
      field_started = false;
    } else if (ch == '\n' || (ch == '\r' && i + 1 < text.size() && text[i + 1] == '\n')) {
      if (ch == '\r') ++i;
      record.push_back(std::move(field));
      records.push_back(std::move(record));
      record.clear();
      field.clear();
      field_started = false;
      ++line;
    } else if (ch == '"') {
      return Error{name + ":" + std::to_string(line) + ": a quote inside an unquoted field"};
    } else {
      field += ch;
      field_started = true;
    }
  }
  if (quoted) return Error{name + ":" + std::to_string(line) + ": a quoted field never ends"};
  if (field_started || !record.empty()) {
    return Error{name + ":" + std::to_string(line) +
                 ": the last row has no line break (cut short)"};
  }
  if (records.empty()) return Error{name + ": empty; expected a header row"};
  CsvTable t;
  t.header = std::move(records.front());
  for (size_t r = 1; r < records.size(); ++r) {
    if (records[r].size() != t.header.size()) {
      return Error{name + ": row " + std::to_string(r + 1) + " has " +
                   std::to_string(records[r].size()) + " fields; the header has " +
                   std::to_string(t.header.size())};
    }
    t.rows.push_back(std::move(records[r]));
  }
  return t;
}

Result<RunResult> read_run(const fs::path& run_dir) {
  RunResult r;
  const fs::path flights = run_dir / "flights.csv";
  auto text = read_text_file(flights, kMaxRunFileBytes);
  if (!text) return text.error();
  auto table = parse_csv(*text, flights.string());
  if (!table) return table.error();
  r.flights = std::move(*table);
  for (const char* col : {"outcome", "touchdown_x_m", "touchdown_y_m", "error_m"}) {
    if (r.flights.column(col) < 0) return Error{flights.string() + ": no column '" + col + "'"};
  }
  const fs::path summary = run_dir / "summary.json";
  auto json_text = read_text_file(summary, kMaxRunFileBytes);
  if (!json_text) return json_text.error();
  const auto j = nlohmann::json::parse(*json_text, nullptr, false);
  if (j.is_discarded() || !j.is_object()) return Error{summary.string() + ": not a JSON object"};
  try {
    r.summary.sim_s = j.at("sim_s").get<double>();
    r.summary.data_flight_fraction = j.at("data_flight_fraction").get<double>();
    r.summary.searches = j.at("searches").get<int>();
    r.summary.aborted_approaches = j.at("aborted_approaches").get<int>();
    r.summary.crashes = j.at("crashes").get<int>();
  } catch (const nlohmann::json::exception& e) {
    return Error{summary.string() + ": not a run's summary (" + e.what() + ")"};
  }
  return r;
}

}  // namespace aerie::campaign
