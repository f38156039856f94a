# Recordings of runs: MCAP files of Foxglove-schema JSON (docs/recording.md).
aerie_add_library(recording
  SOURCES
    src/json_text.cpp
    src/channels.cpp
    src/messages.cpp
    src/jpeg_encoder.cpp
    src/channel_publisher.cpp
    src/flight_recorder.cpp
    src/csv_export.cpp
    src/live_view.cpp
    src/ws_endpoint.cpp
  DEPS aerie::runtime aerie::mcap aerie::core JPEG::JPEG Threads::Threads
       nlohmann_json::nlohmann_json)

# websocketpp 0.8's headers do not compile as C++20; only this file sees them.
set_source_files_properties(src/ws_endpoint.cpp PROPERTIES COMPILE_OPTIONS "-std=c++17")

if(AERIE_BUILD_TESTS)
  aerie_add_test(recording_test LABELS recording
    SOURCES test/json_text_test.cpp test/recorder_test.cpp
    DEPS aerie::recording nlohmann_json::nlohmann_json)
endif()
