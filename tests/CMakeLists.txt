# Integration tests: the `aerie` program end to end, and closed-loop SITL flights.
aerie_add_test(cli_test LABELS cli
  SOURCES cli/mission_cli_test.cpp cli/fly_cli_test.cpp cli/vision_cli_test.cpp
    cli/estimate_cli_test.cpp cli/bounds_cli_test.cpp
  DEPS nlohmann_json::nlohmann_json)
add_dependencies(cli_test aerie)

aerie_add_test(sim_cli_test LABELS cli sitl
  FIRST "TheSeedsThatWereGrounded|APackShortOfCharge"
  SOURCES cli/sim_cli_test.cpp
  DEPS nlohmann_json::nlohmann_json)
add_dependencies(sim_cli_test aerie)

aerie_add_test(sim_outputs_test LABELS cli sitl
  FIRST "AKilledRunResumes|SigkillAtAnyMoment|AFinishedRunIsExtended"
  SOURCES cli/sim_outputs_test.cpp
  DEPS aerie::autonomy nlohmann_json::nlohmann_json)
add_dependencies(sim_outputs_test aerie)

aerie_add_test(recording_cli_test LABELS recording cli sitl
  SOURCES cli/recording_cli_test.cpp)
add_dependencies(recording_cli_test aerie)

aerie_add_test(campaign_cli_test LABELS campaign cli sitl
  SOURCES cli/campaign_cli_test.cpp
  DEPS SQLite::SQLite3 nlohmann_json::nlohmann_json)
add_dependencies(campaign_cli_test aerie)

# Each test process starts its own single-node cluster on the same ports:
# one at a time.
aerie_add_test(campaign_slurm_test LABELS campaign slurm cli sitl LOCK slurm_cluster
  SOURCES cli/campaign_slurm_test.cpp)
add_dependencies(campaign_slurm_test aerie)

aerie_add_test(station_cli_test LABELS station cli sitl
  FIRST "AnUploadIsFlown|LinkFaults"
  SOURCES cli/station_cli_test.cpp
  DEPS aerie::payload SQLite::SQLite3 nlohmann_json::nlohmann_json)
add_dependencies(station_cli_test aerie)

aerie_add_test(vehicle_cli_test LABELS companion cli sitl
  FIRST "AFlightBesideTheAutopilot"
  SOURCES cli/vehicle_cli_test.cpp
  DEPS nlohmann_json::nlohmann_json)
add_dependencies(vehicle_cli_test aerie)

aerie_add_test(vehicle_long_test LABELS companion cli sitl long
  SOURCES cli/vehicle_long_test.cpp
  DEPS nlohmann_json::nlohmann_json)
add_dependencies(vehicle_long_test aerie)

aerie_add_test(sim_long_test LABELS cli sitl long
  SOURCES cli/sim_long_test.cpp
  DEPS aerie::autonomy nlohmann_json::nlohmann_json)
add_dependencies(sim_long_test aerie)

aerie_add_test(autopilot_sitl_test LABELS autopilot sitl
  SOURCES sitl/autopilot_sitl_test.cpp
  DEPS aerie::runtime)

aerie_add_test(control_sitl_test LABELS control sitl
  SOURCES sitl/control_sitl_test.cpp
  DEPS aerie::runtime)

aerie_add_test(vision_sitl_test LABELS vision sitl
  FIRST "DetectionRangeOfEveryTagSize|PoseNeverFlips"
  SOURCES sitl/vision_sitl_test.cpp
  DEPS aerie::runtime opencv_imgcodecs)

aerie_add_test(estimation_sitl_test LABELS estimation sitl
  SOURCES sitl/estimation_sitl_test.cpp
  DEPS aerie::runtime)

aerie_add_test(autonomy_sitl_test LABELS autonomy sitl
  SOURCES sitl/autonomy_sitl_test.cpp
  DEPS aerie::runtime)

# The seed sweep of scripts/seed-sweep.sh (the outdoor scenario, wind 0-30 km/h
# drawn per seed, every flight checked): 20 seeds of 30 min in the default
# suite, on seeds no tuning used; 200 seeds of 2 h as a long test.
add_test(NAME seed_sweep.TwentySeedsOfHalfAnHour
  COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/seed-sweep.sh --seeds 1001:1020 --duration 30m
    --jobs 2 --out ${PROJECT_BINARY_DIR}/test-seed-sweep-20 --aerie $<TARGET_FILE:aerie>)
set_tests_properties(seed_sweep.TwentySeedsOfHalfAnHour PROPERTIES
  LABELS "runtime;sitl" PROCESSORS 2 TIMEOUT 900 COST 2000)
add_test(NAME seed_sweep.TwoHundredSeedsOfTwoHours
  COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/seed-sweep.sh --seeds 1:200 --duration 2h
    --out ${PROJECT_BINARY_DIR}/test-seed-sweep-200 --aerie $<TARGET_FILE:aerie>)
set_tests_properties(seed_sweep.TwoHundredSeedsOfTwoHours PROPERTIES
  LABELS "runtime;sitl;long" PROCESSORS 2 TIMEOUT 10800)

aerie_add_test(fault_matrix_test LABELS autonomy sitl
  SOURCES sitl/fault_matrix_test.cpp
  DEPS aerie::runtime)

aerie_add_test(fault_matrix_long_test LABELS autonomy sitl long
  SOURCES sitl/fault_matrix_long_test.cpp
  DEPS aerie::runtime)

# Every input of fuzz/corpus/ and fuzz/regressions/ through its fuzz target.
aerie_add_test(fuzz_replay_test LABELS core guidance sim vision estimation runtime payload station
  SOURCES fuzz_replay_test.cpp
  DEPS aerie_fuzz_targets)

# The operator's console in Debian's chromium (playwright-core from npm,
# tests/package.json): a station process, a vehicle and the page's buttons.
# Skipped (exit 77) without chromium or tests/node_modules.
find_program(AERIE_NODE node)
if(AERIE_NODE)
  add_test(NAME console_browser_test
    COMMAND ${AERIE_NODE} ${PROJECT_SOURCE_DIR}/tests/browser/console_test.mjs
            $<TARGET_FILE:aerie> ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/screenshots)
  set_tests_properties(console_browser_test PROPERTIES
    LABELS "station;sitl" SKIP_RETURN_CODE 77 TIMEOUT 600)
  # aerie report's page of a small campaign and of one run (docs/campaigns.md).
  add_test(NAME report_browser_test
    COMMAND ${AERIE_NODE} ${PROJECT_SOURCE_DIR}/tests/browser/report_test.mjs
            $<TARGET_FILE:aerie> ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/screenshots)
  set_tests_properties(report_browser_test PROPERTIES
    LABELS "campaign;sitl" SKIP_RETURN_CODE 77 TIMEOUT 600)
endif()

# Our MCAP writer read by the MCAP project's own TypeScript reader
# (@mcap/core, with fzstd) from npm (tests/package.json). Skipped (exit 77)
# without tests/node_modules.
add_executable(mcap_sample mcap/mcap_sample.cpp)
target_link_libraries(mcap_sample PRIVATE aerie::mcap)
aerie_compile_options(mcap_sample)
set_target_properties(mcap_sample PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
if(AERIE_NODE)
  add_test(NAME mcap_reader_test
    COMMAND ${AERIE_NODE} ${PROJECT_SOURCE_DIR}/tests/mcap/reader_test.mjs $<TARGET_FILE:mcap_sample>)
  set_tests_properties(mcap_reader_test PROPERTIES LABELS "mcap" SKIP_RETURN_CODE 77 TIMEOUT 120)
  # A recorded 10-minute run: every message valid against its schema and
  # Foxglove's official one (@foxglove/schemas, Ajv), counts against the
  # statistics, /tf against /truth/pose.
  add_test(NAME recording_reader_test
    COMMAND ${AERIE_NODE} ${PROJECT_SOURCE_DIR}/tests/mcap/recording_test.mjs $<TARGET_FILE:aerie>
            ${PROJECT_SOURCE_DIR}/config/scenarios/outdoor-4h.yaml)
  set_tests_properties(recording_reader_test PROPERTIES LABELS "recording;sitl" SKIP_RETURN_CODE 77 TIMEOUT 300)
  # `aerie sim --live` with a WebSocket client (ws): subprotocols, channels,
  # a subscription at the paced rate.
  add_test(NAME live_view_test
    COMMAND ${AERIE_NODE} ${PROJECT_SOURCE_DIR}/tests/mcap/live_test.mjs $<TARGET_FILE:aerie>
            ${PROJECT_SOURCE_DIR}/config/scenarios/outdoor-4h.yaml)
  set_tests_properties(live_view_test PROPERTIES LABELS "recording;sitl" SKIP_RETURN_CODE 77 TIMEOUT 120)
endif()

# MAVLink on the wire against an independent implementation: node-mavlink
# and mavlink-mappings from npm (tests/package.json), generated from the
# official message definitions, read our frames and send us theirs through
# mavlink_wire_peer. Skipped (exit 77) without tests/node_modules.
add_executable(mavlink_wire_peer mavlink/mavlink_wire_peer.cpp)
target_link_libraries(mavlink_wire_peer PRIVATE aerie::mavlink nlohmann_json::nlohmann_json)
aerie_compile_options(mavlink_wire_peer)
set_target_properties(mavlink_wire_peer PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
if(AERIE_NODE)
  add_test(NAME mavlink_wire_test
    COMMAND ${AERIE_NODE} ${PROJECT_SOURCE_DIR}/tests/mavlink/wire_test.mjs
            $<TARGET_FILE:mavlink_wire_peer>)
  set_tests_properties(mavlink_wire_test PROPERTIES
    LABELS "mavlink" SKIP_RETURN_CODE 77 TIMEOUT 120)
endif()
