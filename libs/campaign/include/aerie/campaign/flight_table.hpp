#pragma once
/// The campaign's flight table as SQLite (DIR/flights.sqlite), beside
/// flights.csv: one table `flights` with the same columns, a column REAL when
/// every value in it is a number and TEXT otherwise, an empty field NULL.
/// For queries such as
///   SELECT "wind.mean_kmh", avg(error_m) FROM flights GROUP BY 1;

#include <filesystem>

#include "aerie/campaign/run_results.hpp"
#include "aerie/core/result.hpp"

namespace aerie::campaign {

/// Writes `table` to `file` through a temporary file and a rename, so a
/// reader never sees half a table.
[[nodiscard]] Status write_flights_sqlite(const std::filesystem::path& file, const CsvTable& table);

}  // namespace aerie::campaign
