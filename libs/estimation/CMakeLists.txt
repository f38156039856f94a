aerie_add_library(estimation
  SOURCES src/ekf.cpp src/estimator.cpp src/accel_consistency.cpp src/vibration.cpp src/stillness.cpp src/inertialnav_log.cpp src/log_replay.cpp src/replay_profile.cpp src/mag_calibration.cpp
  DEPS aerie::msgs aerie::geometry aerie::core ${GeographicLib_LIBRARIES})
target_include_directories(aerie_estimation SYSTEM PUBLIC ${GeographicLib_INCLUDE_DIRS})

if(AERIE_BUILD_TESTS)
  aerie_add_test(estimation_test LABELS estimation
    SOURCES test/ekf_test.cpp test/estimator_test.cpp test/log_replay_test.cpp
            test/stillness_test.cpp test/accel_consistency_test.cpp test/vibration_test.cpp
    DEPS aerie::estimation)
endif()
