# The vehicle's payload data: 16-bit PNG captures, SHA-256, the onboard store.
aerie_add_library(payload
  SOURCES src/png16.cpp src/sha256.cpp src/capture.cpp src/capture_store.cpp
  DEPS aerie::core PNG::PNG SQLite::SQLite3 OpenSSL::Crypto nlohmann_json::nlohmann_json)

if(AERIE_BUILD_TESTS)
  aerie_add_test(payload_test LABELS payload
    SOURCES test/png16_test.cpp test/capture_test.cpp test/capture_store_test.cpp
    DEPS aerie::payload)
endif()
