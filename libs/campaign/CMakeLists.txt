# Campaigns: many `aerie sim` runs over seeds and a sweep, their merged
# flight table and per-cell statistics, and the back ends that run them.
aerie_add_library(campaign
  SOURCES src/campaign_file.cpp src/plan.cpp src/campaign_dir.cpp src/run_results.cpp
          src/statistics.cpp src/local_backend.cpp src/slurm_backend.cpp
          src/report.cpp src/flight_table.cpp
  DEPS aerie::runtime aerie::sim aerie::core SQLite::SQLite3 nlohmann_json::nlohmann_json)

if(AERIE_BUILD_TESTS)
  aerie_add_test(campaign_test LABELS campaign
    SOURCES test/campaign_file_test.cpp test/statistics_test.cpp test/local_backend_test.cpp
            test/report_test.cpp test/flight_table_test.cpp
    DEPS aerie::campaign)
endif()
