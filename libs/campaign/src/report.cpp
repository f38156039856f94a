#include "aerie/campaign/report.hpp"

#include <algorithm>
#include <array>
#include <cstdio>

#include "aerie/campaign/statistics.hpp"
#include "aerie/core/params.hpp"
#include "aerie/core/text.hpp"

namespace aerie::campaign {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

Result<json> read_json_file(const fs::path& file) {
  auto text = read_text_file(file, kMaxRunFileBytes);
  if (!text) return text.error();
  json j = json::parse(*text, nullptr, false);
  if (j.is_discarded() || !j.is_object()) return Error{file.string() + ": not a JSON object"};
  return j;
}

// The columns of `aerie bundle study`'s CSV files (runtime::study_csv).
constexpr std::array<const char*, 5> kStudyColumns = {
    "height_m", "detected_fraction", "height_std_m", "lateral_std_m", "yaw_std_deg"};

// The pad's size and the mean wind of a run, from its effective scenario.
struct RunSetting {
  double pad_size_m = 0.0;
  double wind_kmh = 0.0;
};
Result<RunSetting> run_setting(const fs::path& run_dir) {
  try {
    const auto r = params::Reader::from_file((run_dir / "scenario.yaml").string());
    return RunSetting{r.section("pad").number("size_m"), r.section("wind").number("mean_kmh")};
  } catch (const params::ConfigError& e) {
    return Error{e.what()};
  }
}

// battery.csv as two series, every n-th row so that at most kMaxBatteryPoints
// remain; null for a run without one (written before aerie sim kept it).
Result<json> battery_series(const fs::path& run_dir, const std::string& label) {
  const fs::path file = run_dir / "battery.csv";
  std::error_code ec;
  if (!fs::exists(file, ec)) return json(nullptr);
  auto text = read_text_file(file, kMaxRunFileBytes);
  if (!text) return text.error();
  auto t = parse_csv(*text, file.string());
  if (!t) return t.error();
  const int ct = t->column("t_s"), cs = t->column("soc");
  if (ct < 0 || cs < 0) return Error{file.string() + ": no t_s or soc column"};
  const size_t step = t->rows.size() / kMaxBatteryPoints + 1;
  json th = json::array(), soc = json::array();
  for (size_t i = 0; i < t->rows.size(); ++i) {
    if (i % step != 0 && i + 1 != t->rows.size()) continue;
    const auto a = parse_number(t->rows[i][ct]), b = parse_number(t->rows[i][cs]);
    if (!a || !b)
      return Error{file.string() + ": row " + std::to_string(i + 2) + " is not numbers"};
    th.push_back(*a / 3600.0);
    soc.push_back(*b);
  }
  return json{{"label", label}, {"t_h", th}, {"soc", soc}};
}

// The touchdowns of a flight table (pad and off_pad rows), with their cell.
json touchdowns(const CsvTable& t, const std::function<int(const std::vector<std::string>&)>& cell,
                const std::vector<int>& sweep_columns) {
  json c = json::array(), x = json::array(), y = json::array(), e = json::array(),
       sweep = json::array();
  const int o = t.column("outcome"), cx = t.column("touchdown_x_m"), cy = t.column("touchdown_y_m"),
            ce = t.column("error_m");
  for (const auto& row : t.rows) {
    if (row[o] != "pad" && row[o] != "off_pad") continue;
    const auto px = parse_number(row[cx]), py = parse_number(row[cy]), pe = parse_number(row[ce]);
    if (!px || !py || !pe) continue;
    c.push_back(cell(row));
    x.push_back(*px);
    y.push_back(*py);
    e.push_back(*pe);
    json values = json::array();
    for (const int k : sweep_columns) values.push_back(row[k]);
    sweep.push_back(values);
  }
  return {{"cell", c}, {"x", x}, {"y", y}, {"error", e}, {"sweep", sweep}};
}

json paper_json() {
  const PaperFigures p;
  return {{"sitl_2sigma_m", {p.sitl_major_m, p.sitl_minor_m}},
          {"outdoor_2sigma_m", {p.outdoor_major_m, p.outdoor_minor_m}},
          {"flights_in_4h", p.flights_in_4h},
          {"data_fraction_pct", p.data_fraction_pct}};
}

// Flights, landings and time over the cells' statistics.
json totals(const json& cells) {
  int flights = 0, landings = 0, on_pad = 0;
  double sim_s = 0.0, data_s = 0.0;
  for (const auto& c : cells) {
    const auto& s = c["stats"];
    flights += s["flights"].get<int>();
    landings += s["landings"].get<int>();
    on_pad += s["on_pad"].get<int>();
    sim_s += s["sim_s"].get<double>();
    if (s["data_fraction"].is_number())
      data_s += s["data_fraction"].get<double>() * s["sim_s"].get<double>();
  }
  return {{"flights", flights},
          {"landings", landings},
          {"on_pad", on_pad},
          {"sim_h", sim_s / 3600.0},
          {"data_fraction", sim_s > 0.0 ? data_s / sim_s : 0.0}};
}

void add_hours(json& hours, const json& summary) {
  const auto it = summary.find("time_in_state_s");
  if (it == summary.end() || !it->is_object()) return;
  for (const auto& [state, s] : it->items()) {
    if (!s.is_number()) continue;
    const double before = hours.contains(state) ? hours[state].get<double>() : 0.0;
    hours[state] = before + s.get<double>() / 3600.0;
  }
}

Result<json> run_report(const fs::path& dir) {
  auto run = read_run(dir);
  if (!run) return run.error();
  auto summary = read_json_file(dir / "summary.json");
  if (!summary) return summary.error();
  auto setting = run_setting(dir);
  if (!setting) return setting.error();
  Campaign c;
  c.name = dir.filename().string();
  const Plan plan = make_plan(c);
  PlanResults results{*run};
  const json stats = campaign_json(c, plan, results, {})["cells"][0];
  json hours = json::object();
  add_hours(hours, *summary);
  json cells = json::array({{{"label", "this run"}, {"stats", stats}}});
  auto battery =
      battery_series(dir, "The pack's state of charge (truth), every 10 simulated seconds.");
  if (!battery) return battery.error();
  char subtitle[96];
  std::snprintf(subtitle, sizeof subtitle, "%zu flights in %.1f simulated hours",
                run->flights.rows.size(), run->summary.sim_s / 3600.0);
  return json{{"kind", "run"},
              {"title", "aerie sim: " + dir.filename().string()},
              {"subtitle", subtitle},
              {"pad_size_m", setting->pad_size_m},
              {"wind_kmh", setting->wind_kmh},
              {"sweep_keys", json::array()},
              {"cells", cells},
              {"touchdowns", touchdowns(run->flights, [](const auto&) { return 0; }, {})},
              {"battery", *battery},
              {"time_in_state_h", hours},
              {"totals", totals(cells)},
              {"paper", paper_json()}};
}

Result<json> campaign_report(const fs::path& dir) {
  auto plan = read_json_file(dir / "plan.json");
  if (!plan) return plan.error();
  auto summary = read_json_file(dir / "campaign.json");
  if (!summary) return Error{summary.error().message + " (run aerie campaign to its end first)"};
  auto flights_text = read_text_file(dir / "flights.csv", std::uintmax_t{1} << 30);
  if (!flights_text) return flights_text.error();
  auto flights = parse_csv(*flights_text, (dir / "flights.csv").string());
  if (!flights) return flights.error();
  json sweep_keys = json::array();
  std::vector<int> sweep_columns;
  try {
    for (const auto& axis : plan->at("sweep")) {
      sweep_keys.push_back(axis.at("key"));
      sweep_columns.push_back(flights->column(axis.at("key").get<std::string>()));
      if (sweep_columns.back() < 0)
        return Error{(dir / "flights.csv").string() + ": no column " + axis.at("key").dump()};
    }
    // The cells' labels: their values as the campaign file wrote them (plan.json).
    std::vector<std::string> labels;
    for (const auto& cell : plan->at("cells")) {
      std::string label;
      for (const auto& v : cell) {
        label += (label.empty() ? "" : ", ") + v.at("key").get<std::string>() + "=" +
                 v.at("value").get<std::string>();
      }
      labels.push_back(label);
    }
    const json& stats = summary->at("cells");
    if (stats.size() != labels.size()) {
      return Error{(dir / "campaign.json").string() + ": its cells are not plan.json's"};
    }
    json cells = json::array();
    for (size_t i = 0; i < labels.size(); ++i) {
      cells.push_back({{"label", labels[i].empty() ? "all runs" : labels[i]}, {"stats", stats[i]}});
    }
    // Every finished run's times, and the first run's battery.
    json hours = json::object(), battery = nullptr;
    std::optional<RunSetting> setting;
    for (const auto& r : plan->at("runs")) {
      const fs::path run_dir = dir / "runs" / r.at("id").get<std::string>();
      auto s = read_json_file(run_dir / "summary.json");
      if (!s) continue;  // not finished, or it failed before writing one
      add_hours(hours, *s);
      if (!setting) {
        auto rs = run_setting(run_dir);
        if (!rs) return rs.error();
        setting = *rs;
        auto b = battery_series(run_dir, "Run " + r.at("id").get<std::string>() +
                                             " (the first of the campaign): the pack's state of "
                                             "charge (truth).");
        if (!b) return b.error();
        battery = *b;
      }
    }
    if (!setting) return Error{dir.string() + ": no run of the campaign has finished"};
    const int run_column = flights->column("run");
    if (run_column < 0) return Error{(dir / "flights.csv").string() + ": no column run"};
    const auto cell_of = [&](const std::vector<std::string>& row) {
      // "c<cell>-s<seed>"
      const std::string& id = row[run_column];
      return std::atoi(id.c_str() + 1);
    };
    return json{{"kind", "campaign"},
                {"title", "aerie campaign: " + summary->value("campaign", std::string())},
                {"subtitle", std::to_string(summary->value("runs_finished", 0)) + " of " +
                                 std::to_string(summary->value("runs", 0)) + " runs finished, " +
                                 std::to_string(cells.size()) + " cells"},
                {"pad_size_m", setting->pad_size_m},
                {"wind_kmh", setting->wind_kmh},
                {"sweep_keys", sweep_keys},
                {"cells", cells},
                {"touchdowns", touchdowns(*flights, cell_of, sweep_columns)},
                {"battery", battery},
                {"time_in_state_h", hours},
                {"totals", totals(cells)},
                {"paper", paper_json()}};
  } catch (const json::exception& e) {
    return Error{(dir / "plan.json").string() + " or campaign.json: not a campaign's (" + e.what() +
                 ")"};
  }
}

Result<json> bundle_study_report(const fs::path& dir) {
  std::vector<fs::path> files;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    if (e.path().extension() == ".csv") files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  json study = json::array();
  for (const auto& file : files) {
    auto text = read_text_file(file, kMaxRunFileBytes);
    if (!text) return text.error();
    auto t = parse_csv(*text, file.string());
    if (!t) return t.error();
    if (t->header != std::vector<std::string>(kStudyColumns.begin(), kStudyColumns.end())) continue;
    json series = {{"name", file.stem().string()}};
    for (size_t k = 0; k < kStudyColumns.size(); ++k) series[kStudyColumns[k]] = json::array();
    for (size_t i = 0; i < t->rows.size(); ++i) {
      const bool seen = parse_number(t->rows[i][1]).value_or(0.0) > 0.0;
      for (size_t k = 0; k < kStudyColumns.size(); ++k) {
        const auto v = parse_number(t->rows[i][k]);
        if (!v) return Error{file.string() + ": row " + std::to_string(i + 2) + " is not numbers"};
        // No spread where the bundle was never seen.
        series[kStudyColumns[k]].push_back(seen || k < 2 ? json(*v) : json(nullptr));
      }
    }
    study.push_back(series);
  }
  if (study.empty()) return Error{};
  return json{{"kind", "bundle_study"},
              {"title", "aerie bundle study: " + dir.filename().string()},
              {"subtitle", "Detection and pose noise against height (paper §8.1.1)"},
              {"study", study}};
}

}  // namespace

Result<json> report_data(const fs::path& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return Error{dir.string() + ": not a directory"};
  if (fs::exists(dir / "plan.json", ec)) return campaign_report(dir);
  if (fs::exists(dir / "summary.json", ec)) {
    try {
      return run_report(dir);
    } catch (const json::exception& e) {
      return Error{(dir / "summary.json").string() + ": not a run's summary (" + e.what() + ")"};
    }
  }
  auto study = bundle_study_report(dir);
  if (study || !study.error().message.empty()) return study;
  return Error{dir.string() +
               ": neither a campaign's directory (plan.json), a run's (summary.json) nor a "
               "bundle study's (its CSV files)"};
}

Result<std::string> report_html(const json& data, const ReportAssets& assets) {
  auto chart = read_text_file(assets.chart_js, std::uintmax_t{16} << 20);
  if (!chart) return Error{chart.error().message + " (Chart.js: Debian's libjs-chart.js)"};
  auto script = read_text_file(assets.dir / "report.js", std::uintmax_t{1} << 20);
  if (!script) return script.error();
  auto style = read_text_file(assets.dir / "report.css", std::uintmax_t{1} << 20);
  if (!style) return style.error();
  // "</" only occurs in JSON strings, where "<\/" means the same: the data
  // cannot end its script element.
  std::string payload = data.dump();
  for (size_t at = payload.find("</"); at != std::string::npos; at = payload.find("</", at + 3))
    payload.replace(at, 2, "<\\/");
  const auto escape = [](const std::string& s) {
    std::string out;
    for (const char ch : s) {
      if (ch == '<')
        out += "&lt;";
      else if (ch == '>')
        out += "&gt;";
      else if (ch == '&')
        out += "&amp;";
      else
        out += ch;
    }
    return out;
  };
  const std::string title = escape(data.value("title", std::string("aerie report")));
  std::string html = "<!doctype html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
  html += "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n";
  html += "<title>" + title + "</title>\n<style>\n" + *style + "</style>\n</head>\n<body>\n";
  html += "<header><h1>" + title + "</h1><p>" + escape(data.value("subtitle", std::string())) +
          "</p></header>\n<main id=\"report\"></main>\n";
  html += "<script>\n" + *chart + "\n</script>\n";
  html += "<script type=\"application/json\" id=\"report-data\">" + payload + "</script>\n";
  html += "<script>\n" + *script + "</script>\n</body>\n</html>\n";
  return html;
}

}  // namespace aerie::campaign
