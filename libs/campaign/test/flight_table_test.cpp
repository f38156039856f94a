#include "aerie/campaign/flight_table.hpp"

#include <gtest/gtest.h>
#include <sqlite3.h>
#include <unistd.h>

#include <filesystem>

namespace aerie::campaign {
namespace {

namespace fs = std::filesystem;

TEST(FlightTable, TheSqliteTableHoldsTheRowsWithNumbersAsNumbers) {
  const fs::path file =
      fs::temp_directory_path() / ("aerie_flight_table_" + std::to_string(::getpid()) + ".sqlite");
  CsvTable t;
  t.header = {"run", "wind.mean_kmh", "error_m", "takeoff_health"};
  t.rows = {{"c0-s1", "0", "0.05", ""}, {"c1-s1", "30", "", "gps, \"baro\""}};
  ASSERT_TRUE(write_flights_sqlite(file, t));
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open_v2(file.c_str(), &db, SQLITE_OPEN_READONLY, nullptr), SQLITE_OK);
  sqlite3_stmt* st = nullptr;
  ASSERT_EQ(sqlite3_prepare_v2(db,
                               "SELECT run, \"wind.mean_kmh\" * 2, typeof(error_m), takeoff_health "
                               "FROM flights ORDER BY rowid",
                               -1, &st, nullptr),
            SQLITE_OK);
  ASSERT_EQ(sqlite3_step(st), SQLITE_ROW);
  EXPECT_STREQ(reinterpret_cast<const char*>(sqlite3_column_text(st, 0)), "c0-s1");
  EXPECT_EQ(sqlite3_column_double(st, 1), 0.0);
  EXPECT_STREQ(reinterpret_cast<const char*>(sqlite3_column_text(st, 2)), "real");
  EXPECT_EQ(sqlite3_column_type(st, 3), SQLITE_NULL);
  ASSERT_EQ(sqlite3_step(st), SQLITE_ROW);
  EXPECT_EQ(sqlite3_column_double(st, 1), 60.0);
  EXPECT_STREQ(reinterpret_cast<const char*>(sqlite3_column_text(st, 2)), "null");
  EXPECT_STREQ(reinterpret_cast<const char*>(sqlite3_column_text(st, 3)), "gps, \"baro\"");
  EXPECT_EQ(sqlite3_step(st), SQLITE_DONE);
  sqlite3_finalize(st);
  sqlite3_close(db);
  fs::remove(file);
}

}  // namespace
}  // namespace aerie::campaign
