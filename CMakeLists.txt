cmake_minimum_required(VERSION 3.25)
project(aerie VERSION 0.1.0 DESCRIPTION "Long-duration autonomous rotorcraft stack and SITL simulator"
        LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

option(AERIE_BUILD_TESTS "Build the test suite" ON)
option(AERIE_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
# scripts/test.sh --sanitize builds build-sanitize/ with this on: every target,
# tests included, under AddressSanitizer and UndefinedBehaviorSanitizer, and
# any undefined behaviour stops the program (no recovery) so that a test fails.
option(AERIE_SANITIZE "Build with ASan and UBSan (halting on the first error)" OFF)
# scripts/fuzz.sh builds build-fuzz/ with this on (clang only): the libFuzzer
# programs of fuzz/, everything instrumented for coverage, ASan and UBSan.
option(AERIE_FUZZ "Build the libFuzzer targets of fuzz/ (needs clang)" OFF)
if(AERIE_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "AERIE_FUZZ needs clang (CXX=clang++), not ${CMAKE_CXX_COMPILER_ID}")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all
                      -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
endif()
if(AERIE_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all
                      -fno-omit-frame-pointer -g1)
  add_link_options(-fsanitize=address,undefined)
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(aerie_dependencies)
include(aerie_targets)

if(AERIE_BUILD_TESTS)
  enable_testing()
endif()

# Subsystems in dependency order (DESIGN: core <- geometry <- msgs <- algorithms <- runtime <- apps).
add_subdirectory(libs/core)
add_subdirectory(libs/geometry)
add_subdirectory(libs/msgs)
add_subdirectory(libs/vehicle)
add_subdirectory(libs/guidance)
add_subdirectory(libs/vision)
add_subdirectory(libs/sim)
add_subdirectory(libs/control)
add_subdirectory(libs/estimation)
add_subdirectory(libs/autonomy)
add_subdirectory(libs/payload)
add_subdirectory(libs/station)
add_subdirectory(libs/mavlink)
add_subdirectory(libs/autopilot)
add_subdirectory(libs/companion)
add_subdirectory(libs/mcap)
add_subdirectory(libs/runtime)
add_subdirectory(libs/recording)
add_subdirectory(libs/campaign)
add_subdirectory(apps/aerie)
add_subdirectory(fuzz)

if(AERIE_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(AERIE_BUILD_TESTS)
  add_subdirectory(tests)
endif()
