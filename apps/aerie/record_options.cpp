#include "record_options.hpp"

#include <cstdio>

#include "cli_support.hpp"

namespace aerie::cli {

void add_record_options(CLI::App* command, RecordFlags& flags) {
  command->add_option("--record", flags.file,
                      "Record the run as an indexed MCAP file for Foxglove or Lichtblick "
                      "(docs/recording.md; an existing file is refused unless --force)");
  command
      ->add_option("--record-image-hz", flags.image_hz,
                   "With --record: camera frames kept outside the landings, at most this many a "
                   "second (every frame is kept while landing)")
      ->default_val(1.0);
  command->add_flag("--record-no-images", flags.no_images,
                    "With --record: no camera images (the tags found are still recorded)");
}

std::unique_ptr<recording::FlightRecorder> open_recorder(const RecordFlags& flags, bool replace) {
  if (flags.file.empty()) {
    if (flags.no_images) throw CommandError("--record-no-images: give the file with --record");
    return nullptr;
  }
  recording::RecordOptions o;
  o.image_rate_hz = flags.image_hz;
  o.images = !flags.no_images;
  if (!std::isfinite(flags.image_hz) || flags.image_hz < 0.0 ||
      flags.image_hz > recording::kMaxRecordRate_hz)
    throw CommandError("--record-image-hz: expected frames a second in [0, " +
                       std::to_string(static_cast<int>(recording::kMaxRecordRate_hz)) + "]");
  auto r = recording::FlightRecorder::open(flags.file, o, replace);
  if (!r) throw CommandError(r.error().message);
  return std::move(r).value();
}

void close_recorder(recording::FlightRecorder& recorder, bool quiet) {
  if (Status st = recorder.close(); !st) throw CommandError("--record: " + st.error().message);
  if (quiet) return;
  uint64_t messages = 0;
  for (uint64_t n : recorder.counts()) messages += n;
  std::printf("  recorded to %s (%.1f MB, %llu messages)\n", recorder.path().c_str(),
              static_cast<double>(recorder.bytes()) * 1e-6,
              static_cast<unsigned long long>(messages));
}

}  // namespace aerie::cli
