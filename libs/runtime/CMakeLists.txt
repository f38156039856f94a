aerie_add_library(runtime
  SOURCES
    src/vehicle_config.cpp
    src/flight_stack.cpp
    src/motor_control.cpp
    src/offboard_control.cpp
    src/companion_vehicle.cpp
    src/scripted_flight.cpp
    src/fly.cpp
    src/bundle_study.cpp
    src/ekf_state_source.cpp
    src/sitl_site.cpp
    src/autonomy_run.cpp
    src/run_scoring.cpp
    src/run_stop.cpp
    src/onboard.cpp
    src/fault_matrix.cpp
    src/pad_relocalisation.cpp
    src/landing_frames.cpp
    src/payload_recorder.cpp
    src/run_view.cpp
    src/station_link.cpp
    src/station_session.cpp
    src/mission_check.cpp
    src/autopilot_sitl.cpp
    src/companion_run.cpp
    src/camera_source.cpp
  DEPS aerie::companion aerie::autopilot aerie::station aerie::payload aerie::autonomy aerie::control aerie::estimation aerie::guidance aerie::sim aerie::vision aerie::core opencv_videoio opencv_imgproc)

if(AERIE_BUILD_TESTS)
  aerie_add_test(runtime_test LABELS runtime
    SOURCES test/vehicle_config_test.cpp test/run_scoring_test.cpp test/run_stop_test.cpp test/station_link_test.cpp
      test/offboard_control_test.cpp test/companion_vehicle_test.cpp
      test/station_session_test.cpp test/camera_source_test.cpp
    DEPS aerie::runtime)
endif()
