# Integration tests: the `aerie` program end to end.
aerie_add_test(cli_test LABELS cli
  SOURCES cli/mission_cli_test.cpp
  DEPS nlohmann_json::nlohmann_json)
add_dependencies(cli_test aerie)
