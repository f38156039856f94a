#pragma once
/// `aerie report`: one self-contained HTML page of a run, a campaign or a
/// bundle study (docs/campaigns.md, "The report"). The data are gathered
/// here as JSON; the page inlines Chart.js (Debian's libjs-chart.js), the
/// report's own script and style, and the data, and references nothing on
/// the network.

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "aerie/core/result.hpp"

namespace aerie::campaign {

/// The paper's figures the report compares with (Malyuta et al. 2019):
/// §8.1's SITL study on the true state, §8.2's outdoor 4 h run.
struct PaperFigures {
  double sitl_major_m = 0.09, sitl_minor_m = 0.08;
  double outdoor_major_m = 0.37, outdoor_minor_m = 0.28;
  int flights_in_4h = 22;
  double data_fraction_pct = 10.0;
};

/// The most battery.csv rows a report draws (a week has 60 480; every
/// n-th is kept).
inline constexpr size_t kMaxBatteryPoints = 4000;

/// The data of the page for `dir`: a campaign's directory (plan.json,
/// campaign.json, flights.csv), one run's `aerie sim --out` directory
/// (summary.json, flights.csv, battery.csv, scenario.yaml), or an `aerie
/// bundle study --out` directory (a CSV file per bundle).
[[nodiscard]] Result<nlohmann::json> report_data(const std::filesystem::path& dir);

struct ReportAssets {
  std::filesystem::path dir;  ///< report.js and report.css
  std::filesystem::path chart_js = "/usr/share/javascript/chart.js/chart.min.js";
};

/// The page, with everything inlined.
[[nodiscard]] Result<std::string> report_html(const nlohmann::json& data,
                                              const ReportAssets& assets);

}  // namespace aerie::campaign
