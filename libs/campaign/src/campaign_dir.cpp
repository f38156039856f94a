#include "aerie/campaign/campaign_dir.hpp"

#include <fstream>
#include <nlohmann/json.hpp>

#include "aerie/campaign/run_results.hpp"
#include "aerie/core/durable_file.hpp"
#include "aerie/core/text.hpp"

namespace aerie::campaign {
namespace {

namespace fs = std::filesystem;

// A run's record is ours; anything larger than this is not. A plan holds
// every run's arguments: a few hundred bytes each, kMaxRuns of them at most.
constexpr std::uintmax_t kMaxRecordBytes = 1 << 20;
constexpr std::uintmax_t kMaxPlanBytes = std::uintmax_t{1} << 30;

Status write_json(const fs::path& file, const nlohmann::json& j) {
  const std::string text = j.dump(2) + "\n";
  return write_durably(file, std::span(reinterpret_cast<const uint8_t*>(text.data()), text.size()));
}

// The JSON object in `file`, or none (missing, too large, not an object).
std::optional<nlohmann::json> read_json(const fs::path& file, std::uintmax_t max_bytes) {
  const auto text = read_text_file(file, max_bytes);
  if (!text) return std::nullopt;
  auto j = nlohmann::json::parse(*text, nullptr, false);
  if (j.is_discarded() || !j.is_object()) return std::nullopt;
  return j;
}

nlohmann::json settings_json(const std::vector<Setting>& v) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& s : v) out.push_back({{"key", s.key}, {"value", s.value}});
  return out;
}

}  // namespace

bool is_final_exit(int exit_code) {
  return exit_code >= 0 && exit_code <= 3;
}

Result<CampaignDir> CampaignDir::open(const fs::path& dir) {
  std::error_code ec;
  if (fs::exists(dir, ec)) {
    if (!fs::is_directory(dir, ec)) return Error{dir.string() + ": exists and is not a directory"};
    if (!fs::is_empty(dir, ec) && !fs::exists(dir / "plan.json", ec)) {
      return Error{dir.string() +
                   ": holds files but no campaign (no plan.json); give a new or empty directory"};
    }
  }
  fs::create_directories(dir / "runs", ec);
  if (ec) return Error{(dir / "runs").string() + ": cannot create it: " + ec.message()};
  return CampaignDir(dir);
}

Status CampaignDir::write_plan(const Campaign& c, const Plan& plan) const {
  nlohmann::json sweep = nlohmann::json::array();
  for (const auto& a : c.sweep) {
    nlohmann::json values = nlohmann::json::array();
    for (const auto& v : a.values) values.push_back(v.value);
    sweep.push_back({{"key", a.key}, {"values", values}});
  }
  nlohmann::json cells = nlohmann::json::array();
  for (const auto& cell : plan.cells) cells.push_back(settings_json(cell.values));
  nlohmann::json runs = nlohmann::json::array();
  for (const auto& r : plan.runs) {
    runs.push_back({{"id", r.id}, {"cell", r.cell}, {"seed", r.seed}, {"args", r.sim_args}});
  }
  const nlohmann::json j = {{"name", c.name},
                            {"campaign_file", c.path},
                            {"seeds", {c.seeds.first, c.seeds.last}},
                            {"flights", c.flights},
                            {"duration", c.duration ? nlohmann::json(*c.duration) : nullptr},
                            {"set", settings_json(c.set)},
                            {"sweep", sweep},
                            {"record", to_string(c.record)},
                            {"cells", cells},
                            {"runs", runs}};
  return write_json(dir_ / "plan.json", j);
}

Result<RunSpec> CampaignDir::planned(const std::string& id) const {
  const fs::path file = dir_ / "plan.json";
  const auto j = read_json(file, kMaxPlanBytes);
  if (!j || !j->contains("runs") || !(*j)["runs"].is_array()) {
    return Error{file.string() + ": not a campaign's plan"};
  }
  for (const auto& r : (*j)["runs"]) {
    if (!r.is_object() || r.value("id", "") != id) continue;
    const auto record = parse_record_runs(j->value("record", "none"));
    if (!record) return Error{file.string() + ": \"record\" is none of none, all, failed"};
    try {
      return RunSpec{id, r.at("cell").get<size_t>(), r.at("seed").get<uint64_t>(),
                     r.at("args").get<std::vector<std::string>>(), *record};
    } catch (const nlohmann::json::exception& e) {
      return Error{file.string() + ": run " + printable(id) + ": " + e.what()};
    }
  }
  return Error{file.string() + ": no run '" + printable(id) + "' in the plan"};
}

fs::path CampaignDir::run_dir(const RunSpec& r) const {
  return dir_ / "runs" / r.id;
}
fs::path CampaignDir::recording_path(const RunSpec& r) const {
  return run_dir(r) / "run.mcap";
}

void CampaignDir::settle_recording(const RunSpec& r, int exit_code) const {
  std::error_code ec;
  if (r.record == RecordRuns::kFailed && exit_code == 0) fs::remove(recording_path(r), ec);
}

fs::path CampaignDir::stdout_path(const RunSpec& r) const {
  return dir_ / "runs" / (r.id + ".out");
}
fs::path CampaignDir::stderr_path(const RunSpec& r) const {
  return dir_ / "runs" / (r.id + ".err");
}
fs::path CampaignDir::record_path(const RunSpec& r) const {
  return dir_ / "runs" / (r.id + ".json");
}

std::optional<RunRecord> CampaignDir::finished(const RunSpec& r) const {
  const auto j = read_json(record_path(r), kMaxRecordBytes);
  if (!j || !j->contains("args") || !j->contains("exit") || !(*j)["exit"].is_number_integer())
    return std::nullopt;
  if ((*j)["args"] != nlohmann::json(r.sim_args)) return std::nullopt;
  RunRecord rec;
  rec.exit_code = (*j)["exit"].get<int>();
  rec.wall_s = j->value("wall_s", 0.0);
  if (!is_final_exit(rec.exit_code)) return std::nullopt;
  return rec;
}

bool CampaignDir::stale(const RunSpec& r) const {
  std::error_code ec;
  return fs::exists(record_path(r), ec) && !finished(r);
}

Status CampaignDir::record(const RunSpec& r, const RunRecord& rec) const {
  return write_json(
      record_path(r),
      {{"id", r.id}, {"args", r.sim_args}, {"exit", rec.exit_code}, {"wall_s", rec.wall_s}});
}

std::string CampaignDir::last_error_line(const RunSpec& r) const {
  std::ifstream in(stderr_path(r), std::ios::binary);
  if (!in) return "";
  in.seekg(0, std::ios::end);
  const auto size = static_cast<std::streamoff>(in.tellg());
  const std::streamoff from = size > 4096 ? size - 4096 : 0;
  in.seekg(from);
  std::string tail((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  while (!tail.empty() && (tail.back() == '\n' || tail.back() == '\r')) tail.pop_back();
  // The progress of a terminal run ends in \r; take what follows the last break.
  const auto cut = tail.find_last_of("\r\n");
  return printable(cut == std::string::npos ? tail : tail.substr(cut + 1), 300);
}

}  // namespace aerie::campaign
