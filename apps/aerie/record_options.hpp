#pragma once
// `--record FILE.mcap` and its options, shared by `aerie fly` and `aerie sim`
// (docs/recording.md).

#include <CLI/CLI.hpp>
#include <memory>
#include <string>

#include "aerie/recording/flight_recorder.hpp"

namespace aerie::cli {

struct RecordFlags {
  std::string file;
  double image_hz = 1.0;
  bool no_images = false;
};

void add_record_options(CLI::App* command, RecordFlags& flags);

/// The recorder `flags` ask for (null: no --record); a bad option or a file
/// that cannot be created is a CommandError. `replace`: --force was given.
[[nodiscard]] std::unique_ptr<recording::FlightRecorder> open_recorder(const RecordFlags& flags,
                                                                       bool replace);

/// Finishes the file; a line on stdout says what it holds (unless `quiet`),
/// and a write error is a CommandError.
void close_recorder(recording::FlightRecorder& recorder, bool quiet);

}  // namespace aerie::cli
