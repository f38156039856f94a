aerie_add_library(guidance
  SOURCES
    src/polynomial.cpp
    src/trajectory.cpp
    src/limits.cpp
    src/transfer.cpp
    src/velocity_blend.cpp
    src/mission.cpp
    src/mission_nodes.cpp
    src/mission_file.cpp
    src/geodetic.cpp
    src/geofence.cpp
    src/qgc_plan.cpp
    src/qgc_plan_commands.cpp
    src/qgc_plan_export.cpp
    src/sequencer.cpp
    src/spiral_search.cpp
    src/flatness.cpp
  DEPS aerie::msgs aerie::geometry aerie::core ${GeographicLib_LIBRARIES}
       nlohmann_json::nlohmann_json)
target_include_directories(aerie_guidance SYSTEM PUBLIC ${GeographicLib_INCLUDE_DIRS})

if(AERIE_BUILD_TESTS)
  aerie_add_test(guidance_test LABELS guidance
    SOURCES
      test/polynomial_test.cpp
      test/transfer_test.cpp
      test/mission_test.cpp
      test/mission_corners_test.cpp
      test/qgc_plan_test.cpp
      test/geofence_test.cpp
      test/mission_file_test.cpp
      test/sequencer_test.cpp
      test/spiral_search_test.cpp
      test/flatness_test.cpp
    DEPS aerie::guidance)
endif()
