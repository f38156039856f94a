# The autopilot behind `aerie sim --autopilot` (a test fixture for the
# companion mode): PX4's mode and arming rules as its documentation gives
# them, as pure classes with time passed in.
aerie_add_library(autopilot
  SOURCES src/commander.cpp src/autopilot_link.cpp src/sitl_camera.cpp src/loopback_fixture.cpp
  DEPS aerie::mavlink aerie::msgs aerie::core)

if(AERIE_BUILD_TESTS)
  aerie_add_test(autopilot_test LABELS autopilot
    SOURCES test/commander_test.cpp test/autopilot_link_test.cpp test/sitl_camera_test.cpp
    DEPS aerie::autopilot)
endif()
