add_executable(aerie
  main.cpp
  cli_support.cpp
  mission_commands.cpp
  fly_command.cpp
  vision_commands.cpp
  estimate_command.cpp
  sim_command.cpp
  vehicle_command.cpp
  stop_signals.cpp
  station_commands.cpp
  run_directory.cpp
  run_checkpoint.cpp
  campaign_command.cpp
  report_command.cpp
  record_options.cpp
  log_command.cpp)
target_link_libraries(aerie PRIVATE aerie::campaign aerie::recording aerie::station aerie::runtime aerie::vision opencv_imgcodecs aerie::guidance aerie::core CLI11::CLI11
                      nlohmann_json::nlohmann_json)
# Default configuration files are looked up in AERIE_CONFIG_DIR, else in the
# source tree's config/ this binary was built from.
target_compile_definitions(aerie PRIVATE AERIE_DEFAULT_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config"
                           AERIE_DEFAULT_CONSOLE_DIR="${PROJECT_SOURCE_DIR}/libs/station/web"
                           AERIE_DEFAULT_REPORT_DIR="${PROJECT_SOURCE_DIR}/libs/campaign/report")
aerie_compile_options(aerie)
