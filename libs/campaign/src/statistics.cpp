#include "aerie/campaign/statistics.hpp"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>

#include "aerie/core/text.hpp"
#include "aerie/runtime/run_scoring.hpp"

namespace aerie::campaign {
namespace {

// A sweep value as JSON: a number or a boolean when it is one, else its text.
nlohmann::json value_json(const std::string& text) {
  if (text == "true") return true;
  if (text == "false") return false;
  if (const auto v = parse_number(text); v && std::isfinite(*v)) return *v;
  return text;
}

nlohmann::json optional_json(const std::optional<double>& v) {
  return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
}

// The tallies of one cell over its finished runs.
struct CellTally {
  int runs = 0, flights = 0, pad = 0, off_pad = 0, emergency = 0, autopilot = 0, crashes = 0,
      aborted = 0;
  int searches = 0, aborted_approaches = 0;
  double sim_s = 0.0, data_s = 0.0;
  std::vector<Eigen::Vector2d> touchdowns_P;
  std::vector<double> errors_m;

  void add(const RunResult& r) {
    ++runs;
    searches += r.summary.searches;
    aborted_approaches += r.summary.aborted_approaches;
    sim_s += r.summary.sim_s;
    data_s += r.summary.data_flight_fraction * r.summary.sim_s;
    const auto& t = r.flights;
    const int outcome = t.column("outcome"), x = t.column("touchdown_x_m"),
              y = t.column("touchdown_y_m"), e = t.column("error_m");
    for (const auto& row : t.rows) {
      ++flights;
      const std::string& o = row[outcome];
      if (o == "pad" || o == "off_pad") {
        (o == "pad" ? pad : off_pad) += 1;
        const auto px = parse_number(row[x]), py = parse_number(row[y]), err = parse_number(row[e]);
        if (px && py) touchdowns_P.emplace_back(*px, *py);
        if (err) errors_m.push_back(*err);
      } else if (o == "emergency") {
        ++emergency;
      } else if (o == "autopilot") {
        ++autopilot;
      } else if (o == "crash") {
        ++crashes;
      } else if (o == "aborted") {
        ++aborted;
      }
    }
  }

  [[nodiscard]] nlohmann::json json() const {
    const int landings = pad + off_pad;
    const int ended = flights - aborted;  // still flying when the run ended: no outcome yet
    const Interval ci = wilson_interval(pad, ended);
    std::vector<double> sorted = errors_m;
    std::sort(sorted.begin(), sorted.end());
    std::optional<double> median, largest;
    if (!sorted.empty()) {
      const size_t n = sorted.size();
      median = n % 2 == 1 ? sorted[n / 2] : 0.5 * (sorted[n / 2 - 1] + sorted[n / 2]);
      largest = sorted.back();
    }
    nlohmann::json ellipse = nullptr;
    if (const auto el = runtime::landing_error_2sigma(touchdowns_P)) {
      ellipse = {{"major_m", el->major_m},
                 {"minor_m", el->minor_m},
                 {"major_axis_deg", el->major_axis_deg}};
    }
    const auto per_landing = [&](int count) {
      return landings > 0 ? nlohmann::json(static_cast<double>(count) / landings) : nullptr;
    };
    return {{"runs", runs},
            {"flights", flights},
            {"landings", landings},
            {"on_pad", pad},
            {"off_pad", off_pad},
            {"emergency_landings", emergency},
            {"autopilot_landings", autopilot},
            {"crashes", crashes},
            {"aborted_flights", aborted},
            {"on_pad_rate", ended > 0 ? nlohmann::json(static_cast<double>(pad) / ended) : nullptr},
            {"on_pad_rate_ci95", ended > 0 ? nlohmann::json({ci.lo, ci.hi}) : nullptr},
            {"landing_error_2sigma", ellipse},
            {"error_median_m", optional_json(median)},
            {"error_max_m", optional_json(largest)},
            {"searches_per_landing", per_landing(searches)},
            {"aborted_approaches_per_landing", per_landing(aborted_approaches)},
            {"sim_s", sim_s},
            {"data_fraction", sim_s > 0.0 ? nlohmann::json(data_s / sim_s) : nullptr}};
  }
};

}  // namespace

Interval wilson_interval(int successes, int n, double z) {
  if (n <= 0) return {0.0, 1.0};
  const double nn = n, p = successes / nn, z2 = z * z;
  const double centre = (p + z2 / (2.0 * nn)) / (1.0 + z2 / nn);
  const double half = z / (1.0 + z2 / nn) * std::sqrt(p * (1.0 - p) / nn + z2 / (4.0 * nn * nn));
  return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

Result<std::string> merged_flights_csv(const Campaign& c, const Plan& plan,
                                       const PlanResults& results) {
  const std::vector<std::string>* header = nullptr;
  std::string out;
  for (size_t i = 0; i < plan.runs.size(); ++i) {
    if (!results[i]) continue;
    const auto& t = results[i]->flights;
    if (header == nullptr) {
      header = &t.header;
      out += "run,seed";
      for (const auto& a : c.sweep) out.append(",").append(csv_field(a.key));
      for (const auto& h : t.header) out.append(",").append(csv_field(h));
      out += "\n";
    } else if (t.header != *header) {
      return Error{"runs/" + plan.runs[i].id +
                   "/flights.csv: its columns differ from the other runs' (a run of another "
                   "aerie version?)"};
    }
    const auto& run = plan.runs[i];
    // Appended piece by piece: GCC 12 misreads a + "," + b here (-Wrestrict).
    std::string prefix = run.id;
    prefix.append(",").append(std::to_string(run.seed));
    for (const auto& v : plan.cells[run.cell].values) prefix.append(",").append(csv_field(v.value));
    for (const auto& row : t.rows) {
      out += prefix;
      for (const auto& f : row) out.append(",").append(csv_field(f));
      out += "\n";
    }
  }
  return out;
}

nlohmann::json campaign_json(const Campaign& c, const Plan& plan, const PlanResults& results,
                             const std::vector<std::string>& failed_runs) {
  std::vector<CellTally> tallies(plan.cells.size());
  size_t finished = 0;
  for (size_t i = 0; i < plan.runs.size(); ++i) {
    if (!results[i]) continue;
    ++finished;
    tallies[plan.runs[i].cell].add(*results[i]);
  }
  nlohmann::json cells = nlohmann::json::array();
  for (const auto& cell : plan.cells) {
    nlohmann::json sweep = nlohmann::json::object();
    for (const auto& v : cell.values) sweep[v.key] = value_json(v.value);
    nlohmann::json j = tallies[cell.index].json();
    j["sweep"] = sweep;
    cells.push_back(j);
  }
  return {{"campaign", c.name},
          {"seeds", {c.seeds.first, c.seeds.last}},
          {"flights_per_run", c.flights > 0 ? nlohmann::json(c.flights) : nullptr},
          {"duration_per_run", c.duration ? nlohmann::json(*c.duration) : nullptr},
          {"runs", plan.runs.size()},
          {"runs_finished", finished},
          {"runs_failed", failed_runs},
          {"cells", cells}};
}

}  // namespace aerie::campaign
