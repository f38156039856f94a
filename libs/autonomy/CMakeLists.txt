aerie_add_library(autonomy
  SOURCES src/master.cpp src/autopilot.cpp src/autonomy_params.cpp src/takeoff_autopilot.cpp
    src/mission_autopilot.cpp src/landing_autopilot.cpp src/emergency_lander.cpp
    src/battery_policy.cpp src/health_monitor.cpp src/position_hold.cpp src/storage.cpp
    src/storage_snapshot.cpp
    src/engine.cpp
  DEPS aerie::vision aerie::estimation aerie::guidance aerie::control aerie::msgs
    aerie::geometry aerie::core SQLite::SQLite3)

if(AERIE_BUILD_TESTS)
  aerie_add_test(autonomy_test LABELS autonomy
    SOURCES test/master_test.cpp test/storage_test.cpp test/battery_policy_test.cpp
      test/engine_test.cpp test/position_hold_test.cpp test/landing_autopilot_test.cpp
      test/takeoff_autopilot_test.cpp
    DEPS aerie::autonomy SQLite::SQLite3)
endif()
