# MCAP recordings (https://mcap.dev/spec): the writer, on core and libzstd.
aerie_add_library(mcap
  SOURCES src/writer.cpp src/reader.cpp
  DEPS aerie::core PkgConfig::ZSTD)

if(AERIE_BUILD_TESTS)
  aerie_add_test(mcap_test LABELS mcap
    SOURCES test/conformance_test.cpp test/writer_test.cpp
    DEPS aerie::mcap PkgConfig::ZSTD nlohmann_json::nlohmann_json)
endif()
