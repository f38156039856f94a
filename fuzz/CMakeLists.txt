# The fuzz targets (fuzz_targets.hpp). The library is part of every build:
# tests/fuzz_replay_test replays the corpora through it. With AERIE_FUZZ
# (scripts/fuzz.sh: clang, build-fuzz/), every target also becomes a
# libFuzzer program build-fuzz/fuzz/fuzz_<name>.
# The station's targets are a library of their own: their fuzzers link the
# station, the payload and the core alone.
add_library(aerie_fuzz_station STATIC station_targets.cpp scratch.cpp)
target_include_directories(aerie_fuzz_station PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(aerie_fuzz_station PUBLIC aerie::station aerie::payload aerie::core)
target_compile_definitions(aerie_fuzz_station PRIVATE AERIE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
aerie_compile_options(aerie_fuzz_station)

# The MAVLink codec's targets link the codec and the autopilot fixture alone.
add_library(aerie_fuzz_mavlink STATIC mavlink_targets.cpp autopilot_targets.cpp)
target_include_directories(aerie_fuzz_mavlink PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(aerie_fuzz_mavlink PUBLIC aerie::autopilot aerie::mavlink)
aerie_compile_options(aerie_fuzz_mavlink)

add_library(aerie_fuzz_targets STATIC
  fuzz_targets.cpp config_targets.cpp data_targets.cpp)
target_include_directories(aerie_fuzz_targets PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(aerie_fuzz_targets PUBLIC aerie_fuzz_station aerie_fuzz_mavlink aerie::campaign aerie::recording aerie::runtime aerie::vision
                      aerie::estimation opencv_imgcodecs)
target_compile_definitions(aerie_fuzz_targets PRIVATE AERIE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
aerie_compile_options(aerie_fuzz_targets)

if(AERIE_FUZZ)
  foreach(target mission plan vehicle scenario camera bundle fault_matrix overrides inertialnav image
                 station_request capture_png mavlink camera_channel autopilot_link campaign recording)
    add_executable(fuzz_${target} fuzz_main.cpp)
    target_compile_definitions(fuzz_${target} PRIVATE AERIE_FUZZ_TARGET=${target})
    if(target STREQUAL "station_request" OR target STREQUAL "capture_png")
      target_link_libraries(fuzz_${target} PRIVATE aerie_fuzz_station)
    elseif(target MATCHES "^(mavlink|camera_channel|autopilot_link)$")
      target_link_libraries(fuzz_${target} PRIVATE aerie_fuzz_mavlink)
    else()
      target_link_libraries(fuzz_${target} PRIVATE aerie_fuzz_targets)
    endif()
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
    set_target_properties(fuzz_${target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY
                          ${PROJECT_BINARY_DIR}/fuzz)
  endforeach()
endif()
