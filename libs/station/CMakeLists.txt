# The landing station: its HTTP API (cpp-httplib), catalogue (SQLite) and
# tokens, and the client the vehicle and the `aerie station` commands use.
aerie_add_library(station
  SOURCES src/api.cpp src/catalogue.cpp src/tokens.cpp src/server.cpp src/routes.cpp
          src/client.cpp
  DEPS aerie::payload aerie::core PkgConfig::HTTPLIB SQLite::SQLite3 OpenSSL::Crypto
       nlohmann_json::nlohmann_json)

if(AERIE_BUILD_TESTS)
  aerie_add_test(station_test LABELS station
    SOURCES test/catalogue_test.cpp test/server_test.cpp
    DEPS aerie::station)
endif()
