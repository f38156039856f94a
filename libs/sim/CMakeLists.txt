aerie_add_library(sim
  SOURCES
    src/vehicle_model.cpp
    src/dynamics.cpp
    src/battery.cpp
    src/wind.cpp
    src/sensor_models.cpp
    src/faults.cpp
    src/scenario.cpp
    src/simulator.cpp
    src/camera_renderer.cpp
    src/ground_shader.cpp
    src/thermal_field.cpp
    src/thermal_camera.cpp
  DEPS aerie::vehicle aerie::msgs aerie::vision aerie::geometry aerie::core ${GeographicLib_LIBRARIES})
# The shader's AVX2 and scalar paths must give the same bits: no fused
# multiply-adds, whatever -march a build adds (src/ground_shader.hpp).
set_source_files_properties(src/ground_shader.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
target_include_directories(aerie_sim SYSTEM PUBLIC ${GeographicLib_INCLUDE_DIRS})

if(AERIE_BUILD_TESTS)
  aerie_add_test(sim_test LABELS sim
    SOURCES
      test/dynamics_test.cpp
      test/battery_test.cpp
      test/wind_test.cpp
      test/sensors_test.cpp
      test/scenario_test.cpp
      test/simulator_test.cpp
      test/ground_shader_test.cpp
      test/thermal_camera_test.cpp
    DEPS aerie::sim)
endif()
