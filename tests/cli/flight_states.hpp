#pragma once
// The master states each flight went through, and the events that moved it,
// read from a run's events.csv (t_s, event, from_state, to_state, detail).

#include <string>
#include <vector>

#include "run_aerie.hpp"

namespace aerie::testing {

struct FlightStates {
  std::vector<std::string> states, causes;
};

/// A flight begins at each entry into `takeoff`; events within a state are skipped.
inline std::vector<FlightStates> flights_from_events(const std::string& events_csv) {
  std::vector<FlightStates> flights;
  const auto rows = csv_rows(events_csv);
  for (size_t i = 1; i < rows.size(); ++i) {
    const auto& r = rows[i];
    if (r.size() < 4 || r[2] == r[3]) continue;
    if (r[3] == "takeoff") flights.emplace_back();
    if (flights.empty()) continue;
    flights.back().states.push_back(r[3]);
    flights.back().causes.push_back(r[1]);
  }
  return flights;
}

}  // namespace aerie::testing
