# MCAP recordings (https://mcap.dev/spec): the writer, on nothing but core.
aerie_add_library(mcap
  SOURCES src/writer.cpp
  DEPS aerie::core)

if(AERIE_BUILD_TESTS)
  aerie_add_test(mcap_test LABELS mcap
    SOURCES test/conformance_test.cpp
    DEPS aerie::mcap nlohmann_json::nlohmann_json)
endif()
