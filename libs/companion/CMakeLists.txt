# The companion computer's side of a MAVLink autopilot (PX4's OFFBOARD,
# ArduCopter's GUIDED): what it knows of the autopilot from its telemetry,
# the telemetry rates it asks for, and the offboard entry sequence with its
# commands, as pure classes with time passed in.
aerie_add_library(companion
  SOURCES src/autopilot_view.cpp src/offboard_session.cpp src/companion_params.cpp
          src/stream_requests.cpp
  DEPS aerie::mavlink aerie::msgs aerie::core)

if(AERIE_BUILD_TESTS)
  aerie_add_test(companion_test LABELS companion
    SOURCES test/offboard_session_test.cpp test/stream_requests_test.cpp
    DEPS aerie::companion aerie::autopilot)
endif()
