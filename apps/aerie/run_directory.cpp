#include "run_directory.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <fstream>

#include "aerie/core/text.hpp"
#include "cli_support.hpp"

namespace aerie::cli {

namespace fs = std::filesystem;

const char* const kFlightsHeader =
    "flight,takeoff_s,touchdown_s,outcome,touchdown_x_m,touchdown_y_m,error_m,mission_s,search_s,"
    "min_soc,gps_error_m,max_distance_m,takeoff_health,mission,mission_version";

const char* const kBatteryHeader = "t_s,soc,voltage_v,state";

const std::vector<std::string>& RunDirectory::run_files() {
  static const std::vector<std::string> kFiles{
      "events.csv",        "flights.csv",          "resources.csv",    "battery.csv",
      "summary.json",      "scenario.yaml",        "engine.sqlite",    "engine.sqlite-wal",
      "engine.sqlite-shm", "engine.sqlite.tmp",    "summary.json.tmp", "scenario.yaml.tmp",
      "checkpoint.sqlite", "checkpoint.sqlite.tmp"};
  return kFiles;
}

RunDirectory::RunDirectory(const fs::path& dir, bool force) : dir_(dir) {
  std::error_code ec;
  fs::create_directories(dir_, ec);
  if (ec) {
    throw CommandError(dir_.string() + ": cannot create the output directory (" + ec.message() +
                       ")");
  }
  if (force) {
    for (const std::string& sub : {payload_path(), (dir_ / "station").string()}) {
      fs::remove_all(sub, ec);
      if (ec) throw CommandError(sub + ": cannot remove it for --force (" + ec.message() + ")");
    }
    for (const auto& name : run_files()) {
      fs::remove(dir_ / name, ec);
      if (ec) {
        throw CommandError((dir_ / name).string() + ": cannot remove it for --force (" +
                           ec.message() + ")");
      }
    }
  }
  for (const auto& entry : fs::directory_iterator(dir_, ec)) {
    throw CommandError(
        dir_.string() + ": the output directory is not empty (it holds " +
        entry.path().filename().string() +
        "); give --resume to continue its run, --force to replace its files, or another --out");
  }
  if (ec) throw CommandError(dir_.string() + ": cannot list the directory (" + ec.message() + ")");
  events_ = open_csv("events.csv", "t_s,event,from_state,to_state,detail");
  flights_ = open_csv("flights.csv", kFlightsHeader);
  resources_ = open_csv("resources.csv", "sim_s,wall_s,flights,rss_mb,storage_bytes");
  battery_ = open_csv("battery.csv", kBatteryHeader);
}

RunDirectory::RunDirectory(const fs::path& dir, const CsvSizes& sizes) : dir_(dir) {
  events_ = reopen_csv("events.csv", sizes.events);
  flights_ = reopen_csv("flights.csv", sizes.flights);
  resources_ = reopen_csv("resources.csv", sizes.resources);
  battery_ = sizes.battery > 0 ? reopen_csv("battery.csv", sizes.battery)
                               : open_csv("battery.csv", kBatteryHeader);
  restore_storage();
}

std::string RunDirectory::payload_path() const {
  return (dir_ / "payload").string();
}

std::string RunDirectory::storage_path() const {
  return (dir_ / "engine.sqlite").string();
}

std::string RunDirectory::checkpoint_path() const {
  return (dir_ / "checkpoint.sqlite").string();
}

RunDirectory::File RunDirectory::reopen_csv(const std::string& name, uint64_t size) {
  const std::string path = (dir_ / name).string();
  const int fd = ::open(path.c_str(), O_WRONLY | O_APPEND | O_CLOEXEC);
  if (fd < 0) throw CommandError(path + ": cannot open the run's file to resume it");
  File f(fd, size);
  struct stat st {};
  if (::fstat(fd, &st) != 0 || static_cast<uint64_t>(st.st_size) < size) {
    throw CommandError(path + ": shorter than at the checkpoint (" + std::to_string(size) +
                       " bytes); the run directory was changed since, and cannot be resumed");
  }
  // Rows written after the checkpoint belong to the part of the run that is
  // flown again.
  if (::ftruncate(fd, static_cast<off_t>(size)) != 0)
    throw CommandError(path + ": cannot cut the file back to the checkpoint");
  return f;
}

void RunDirectory::restore_storage() {
  // The engine restarts from the checkpoint's storage, as a vehicle restarts
  // from its permanent memory; what it wrote after the checkpoint is redone.
  const fs::path tmp = dir_ / "engine.sqlite.tmp";
  std::error_code ec;
  fs::copy_file(checkpoint_path(), tmp, fs::copy_options::overwrite_existing, ec);
  if (ec) throw CommandError(tmp.string() + ": cannot copy the checkpoint (" + ec.message() + ")");
  for (const char* suffix : {"-wal", "-shm"}) fs::remove(storage_path() + suffix, ec);
  fs::rename(tmp, storage_path(), ec);
  if (ec) {
    throw CommandError(storage_path() + ": cannot restore it from the checkpoint (" + ec.message() +
                       ")");
  }
}

RunDirectory::File& RunDirectory::File::operator=(File&& o) noexcept {
  if (this != &o) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = o.fd_;
    size_ = o.size_;
    o.fd_ = -1;
  }
  return *this;
}

RunDirectory::File::~File() {
  if (fd_ >= 0) ::close(fd_);
}

RunDirectory::File RunDirectory::open_csv(const std::string& name, const char* header) {
  const int fd = ::open((dir_ / name).string().c_str(),
                        O_WRONLY | O_CREAT | O_TRUNC | O_APPEND | O_CLOEXEC, 0644);
  if (fd < 0) throw CommandError((dir_ / name).string() + ": cannot create the file");
  File f(fd, 0);
  append(f, name, std::string(header) + "\n");
  return f;
}

void RunDirectory::append(File& f, const std::string& name, const std::string& row) {
  // One write per row, straight to the kernel: a killed run leaves every row
  // written before it, and no part of a row.
  size_t done = 0;
  while (done < row.size()) {
    const ssize_t n = ::write(f.fd(), row.data() + done, row.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw CommandError((dir_ / name).string() + ": cannot write the file");
    done += static_cast<size_t>(n);
  }
  f.grew(row.size());
}

void RunDirectory::write_scenario(const std::string& effective_yaml) {
  write_file_atomically((dir_ / "scenario.yaml").string(), effective_yaml);
}

void RunDirectory::event(const autonomy::EventRecord& e) {
  char t[32];
  std::snprintf(t, sizeof t, "%.2f,", e.t_s);
  append(events_, "events.csv",
         t + csv_field(e.event) + "," + csv_field(e.from) + "," + csv_field(e.to) + "," +
             csv_field(e.detail) + "\n");
}

void RunDirectory::engine_flight(const autonomy::FlightRecord& f) {
  append(flights_, "flights.csv", engine_flight_row(f));
}

void RunDirectory::flight(const runtime::ScoredFlight& f) {
  append(flights_, "flights.csv", flight_row(f));
}

namespace {

double rss_mb() {
  std::ifstream statm("/proc/self/statm");
  long pages_total = 0, pages_resident = 0;
  if (!(statm >> pages_total >> pages_resident)) return 0.0;
  return static_cast<double>(pages_resident) * static_cast<double>(::sysconf(_SC_PAGESIZE)) / 1e6;
}

}  // namespace

void RunDirectory::resources(double sim_s, double wall_s, int flights) {
  uintmax_t bytes = 0;
  std::error_code ec;
  for (const char* suffix : {"", "-wal", "-shm"}) {
    const auto n = fs::file_size(storage_path() + suffix, ec);
    if (!ec) bytes += n;
  }
  char row[160];
  std::snprintf(row, sizeof row, "%.1f,%.2f,%d,%.1f,%ju\n", sim_s, wall_s, flights, rss_mb(),
                bytes);
  append(resources_, "resources.csv", row);
}

void RunDirectory::sample(const runtime::RunSample& s) {
  char row[128];
  std::snprintf(row, sizeof row, "%.2f,%.4f,%.3f,%.*s\n", s.t_s, s.soc, s.voltage_v,
                static_cast<int>(s.state.size()), s.state.data());
  append(battery_, "battery.csv", row);
}

void RunDirectory::summary(const std::string& json_text) {
  write_file_atomically((dir_ / "summary.json").string(), json_text);
}

std::string flight_row(const runtime::ScoredFlight& f) {
  char line[256];
  if (f.has_touchdown) {
    std::snprintf(line, sizeof line, "%d,%.2f,%.2f,%s,%.4f,%.4f,%.4f,%.2f,%.2f,%.4f,%.3f,%.2f,",
                  f.engine.number, f.engine.takeoff_s, f.engine.touchdown_s, f.outcome.c_str(),
                  f.touchdown_P.x(), f.touchdown_P.y(), f.error_m, f.engine.mission_s,
                  f.engine.search_s, f.engine.min_soc, f.gps_error_m, f.max_distance_m);
  } else {
    std::snprintf(line, sizeof line, "%d,%.2f,,%s,,,,%.2f,%.2f,%.4f,,%.2f,", f.engine.number,
                  f.engine.takeoff_s, f.outcome.c_str(), f.engine.mission_s, f.engine.search_s,
                  f.engine.min_soc, f.max_distance_m);
  }
  return line + csv_field(f.engine.takeoff_health) + "," + csv_field(f.engine.mission_name) + "," +
         std::to_string(f.engine.mission_version) + "\n";
}

std::string engine_flight_row(const autonomy::FlightRecord& f) {
  char line[256];
  char touchdown[32] = "";
  if (f.touchdown_s >= 0.0) std::snprintf(touchdown, sizeof touchdown, "%.2f", f.touchdown_s);
  std::snprintf(line, sizeof line, "%d,%.2f,%s,", f.number, f.takeoff_s, touchdown);
  char rest[128];
  std::snprintf(rest, sizeof rest, ",,,,%.2f,%.2f,%.4f,,,", f.mission_s, f.search_s, f.min_soc);
  return line + csv_field(f.outcome) + rest + csv_field(f.takeoff_health) + "," +
         csv_field(f.mission_name) + "," + std::to_string(f.mission_version) + "\n";
}

}  // namespace aerie::cli
