aerie_add_library(autonomy
  SOURCES src/master.cpp src/autopilot.cpp src/autonomy_params.cpp src/takeoff_autopilot.cpp
    src/mission_autopilot.cpp src/landing_autopilot.cpp src/emergency_lander.cpp
    src/battery_policy.cpp src/health_monitor.cpp src/storage.cpp src/engine.cpp
  DEPS aerie::vision aerie::estimation aerie::guidance aerie::control aerie::msgs
    aerie::geometry aerie::core SQLite::SQLite3)
