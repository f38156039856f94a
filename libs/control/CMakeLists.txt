aerie_add_library(control
  SOURCES
    src/control_params.cpp
    src/translation_controller.cpp
    src/attitude_controller.cpp
    src/mixer.cpp
    src/emergency_landing.cpp
    src/flight_controller.cpp
    src/land_detector.cpp
  DEPS aerie::msgs aerie::geometry aerie::core)

if(AERIE_BUILD_TESTS)
  aerie_add_test(control_test LABELS control
    SOURCES test/mixer_test.cpp test/controllers_test.cpp
    DEPS aerie::control)
endif()
