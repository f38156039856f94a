#pragma once
/// The files of an `aerie sim` run in its --out directory, written as the run
/// goes so that a run stopped at any moment -- a signal, a crash of the
/// machine, SIGKILL -- leaves what it had done readable:
///   events.csv     one row per engine event, appended and flushed as it happens
///   flights.csv    one row per flight, appended and flushed at its end
///   resources.csv  every simulated hour: wall time, memory, storage size
///   battery.csv    every 10 simulated seconds: the pack's charge, the master state
///   summary.json   at the end, written atomically (a temporary file renamed)
///   scenario.yaml  the effective scenario, at the start
///   engine.sqlite  the engine's permanent storage (its own WAL journal)
///   checkpoint.sqlite  the latest checkpoint (run_checkpoint.hpp)
///   payload/       the onboard store's capture files (payload/capture_store.hpp)
/// A directory that already holds files is refused unless `--force` (its run
/// files are removed first) or `--resume` (the run is continued from its
/// checkpoint: the CSV files cut back to it and appended to, the storage
/// restored from it) is given.

#include <filesystem>
#include <memory>
#include <string>

#include "aerie/runtime/autonomy_run.hpp"
#include "run_checkpoint.hpp"

namespace aerie::cli {

class RunDirectory {
 public:
  /// Creates or checks `dir` (throws CommandError naming it on failure).
  RunDirectory(const std::filesystem::path& dir, bool force);
  /// Reopens the run in `dir` at its checkpoint, whose files had `sizes`.
  RunDirectory(const std::filesystem::path& dir, const CsvSizes& sizes);

  [[nodiscard]] std::string checkpoint_path() const;
  /// How far the CSV files have been written.
  [[nodiscard]] CsvSizes sizes() const {
    return {events_.size(), flights_.size(), resources_.size(), battery_.size()};
  }
  [[nodiscard]] std::string storage_path() const;
  /// The onboard capture store (payload/), indexed in the storage.
  [[nodiscard]] std::string payload_path() const;
  void write_scenario(const std::string& effective_yaml);
  void event(const autonomy::EventRecord& e);
  void flight(const runtime::ScoredFlight& f);
  /// A flight as the engine alone saw it (`aerie vehicle`: no truth, so the
  /// touchdown position, error, GPS error and distance columns are empty).
  void engine_flight(const autonomy::FlightRecord& f);
  void resources(double sim_s, double wall_s, int flights);
  void sample(const runtime::RunSample& s);
  void summary(const std::string& json_text);

  /// The names of the files a run writes (what --force removes).
  static const std::vector<std::string>& run_files();

 private:
  /// An append-only file descriptor: each row goes out in one write(2), so a
  /// killed process leaves whole rows only.
  class File {
   public:
    File() = default;
    File(int fd, uint64_t size) : fd_(fd), size_(size) {}
    File(File&& o) noexcept : fd_(o.fd_), size_(o.size_) { o.fd_ = -1; }
    File& operator=(File&& o) noexcept;
    ~File();
    [[nodiscard]] int fd() const { return fd_; }
    [[nodiscard]] uint64_t size() const { return size_; }
    void grew(uint64_t n) { size_ += n; }

   private:
    int fd_ = -1;
    uint64_t size_ = 0;
  };
  File open_csv(const std::string& name, const char* header);
  /// Opens a run's CSV file cut back to `size` bytes, for appending.
  File reopen_csv(const std::string& name, uint64_t size);
  void restore_storage();
  void append(File& f, const std::string& name, const std::string& row);

  std::filesystem::path dir_;
  File events_, flights_, resources_, battery_;
};

/// A flights.csv row (with its line end) and the header it goes under.
[[nodiscard]] std::string flight_row(const runtime::ScoredFlight& f);
[[nodiscard]] std::string engine_flight_row(const autonomy::FlightRecord& f);
extern const char* const kFlightsHeader;

}  // namespace aerie::cli
