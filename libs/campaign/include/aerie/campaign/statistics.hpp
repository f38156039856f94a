#pragma once
/// A campaign's results: the merged flight table (one row per flight of
/// every run, with the run's seed and sweep values) and the statistics of
/// each sweep cell (docs/campaigns.md, "campaign.json").

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "aerie/campaign/plan.hpp"
#include "aerie/campaign/run_results.hpp"

namespace aerie::campaign {

struct Interval {
  double lo = 0.0;
  double hi = 0.0;
};

/// The Wilson score interval of a proportion `successes` of `n` (E. B.
/// Wilson, "Probable inference, the law of succession, and statistical
/// inference", JASA 22, 1927), at `z` standard deviations (1.96: 95 %).
/// [0, 1] when n is 0.
[[nodiscard]] Interval wilson_interval(int successes, int n, double z = 1.959963984540054);

/// The finished runs' results in the plan's order: `results[i]` belongs to
/// `plan.runs[i]`, empty for a run that has not finished (or whose files
/// could not be read).
using PlanResults = std::vector<std::optional<RunResult>>;

/// flights.csv of the campaign: `run`, `seed`, one column per sweep key,
/// then the runs' own columns. Fails when two runs' tables differ in their
/// columns.
[[nodiscard]] Result<std::string> merged_flights_csv(const Campaign& c, const Plan& plan,
                                                     const PlanResults& results);

/// campaign.json: the campaign, its runs and a list `cells`, each with its
/// sweep values and statistics.
[[nodiscard]] nlohmann::json campaign_json(const Campaign& c, const Plan& plan,
                                           const PlanResults& results,
                                           const std::vector<std::string>& failed_runs);

}  // namespace aerie::campaign
