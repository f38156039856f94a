# Helpers that give every project target the same compile options, layout and labels.

# Warnings are errors for project code only; third-party headers come in as SYSTEM
# through their imported targets.
function(aerie_compile_options target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                         -Wno-sign-conversion -Werror)
  # The sanitizers' instrumentation makes GCC's flow analysis report
  # uninitialised uses inside libstdc++ that are not there (GCC's manual
  # warns of such false positives under -fsanitize).
  if(AERIE_SANITIZE AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_compile_options(${target} PRIVATE -Wno-maybe-uninitialized)
  endif()
endfunction()

# aerie_add_library(<name> [SOURCES ...] [DEPS ...])
# Creates target aerie_<name> (alias aerie::<name>) with public headers in
# libs/<name>/include/aerie/<name>/.
function(aerie_add_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  set(target aerie_${name})
  if(ARG_SOURCES)
    add_library(${target} STATIC ${ARG_SOURCES})
    target_include_directories(${target} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
    target_link_libraries(${target} PUBLIC ${ARG_DEPS})
    aerie_compile_options(${target})
  else()
    add_library(${target} INTERFACE)
    target_include_directories(${target} INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
    target_link_libraries(${target} INTERFACE ${ARG_DEPS})
  endif()
  add_library(aerie::${name} ALIAS ${target})
endfunction()

# aerie_add_test(<name> LABELS <library> [more labels] SOURCES ... [DEPS ...] [FIRST <regex>])
# One GoogleTest executable; each test case is registered with ctest and carries the labels.
# FIRST: the tests whose names match take long; ctest starts them before the
# others even on a tree with no timings yet (COST), so that no long test
# starts last and runs alone on one core while the other idles.
function(aerie_add_test name)
  cmake_parse_arguments(ARG "" "FIRST;LOCK" "SOURCES;DEPS;LABELS" ${ARGN})
  if(NOT ARG_LABELS)
    message(FATAL_ERROR "aerie_add_test(${name}): every test needs a library label")
  endif()
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE AERIE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                             AERIE_BINARY_DIR="${PROJECT_BINARY_DIR}")
  aerie_compile_options(${name})
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
  gtest_discover_tests(${name} TEST_PREFIX "${name}." DISCOVERY_TIMEOUT 60)
  # The labels are set once the tests are known, from the list the discovery
  # leaves in ${name}_TESTS: passed through gtest_discover_tests' PROPERTIES,
  # a list of labels is split into separate key/value pairs, and every label
  # after the first is lost.
  # Long tests (a week of simulated operations) get hours, not ctest's default 25 min.
  set(timeout "")
  if("long" IN_LIST ARG_LABELS)
    set(timeout " TIMEOUT 14400")
  endif()
  # LOCK: tests that hold one resource of the machine (a daemon's port) run
  # one at a time, also under ctest -j.
  if(ARG_LOCK)
    string(APPEND timeout " RESOURCE_LOCK ${ARG_LOCK}")
  endif()
  set(label_file "${CMAKE_CURRENT_BINARY_DIR}/${name}_labels.cmake")
  set(first "")
  if(ARG_FIRST)
    string(CONCAT first "  foreach(t IN LISTS ${name}_TESTS)\n    if(t MATCHES \"${ARG_FIRST}\")\n"
                 "      set_tests_properties(\${t} PROPERTIES COST 1000)\n    endif()\n  endforeach()\n")
  endif()
  file(WRITE "${label_file}"
       "if(${name}_TESTS)\n  set_tests_properties(\${${name}_TESTS} PROPERTIES LABELS \"${ARG_LABELS}\"${timeout})\n${first}endif()\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES "${label_file}")
endfunction()

# aerie_add_benchmark(<library>): bench/<library>_bench.cpp -> build/bin/<library>_bench
function(aerie_add_benchmark library)
  cmake_parse_arguments(ARG "" "" "DEPS" ${ARGN})
  set(target ${library}_bench)
  add_executable(${target} ${CMAKE_CURRENT_SOURCE_DIR}/${library}_bench.cpp)
  target_link_libraries(${target} PRIVATE ${ARG_DEPS} benchmark::benchmark)
  target_compile_definitions(${target} PRIVATE AERIE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  aerie_compile_options(${target})
endfunction()
