#include "log_command.hpp"

#include <cstdio>
#include <memory>

#include "aerie/recording/csv_export.hpp"
#include "cli_support.hpp"

namespace aerie::cli {
namespace {

struct ExportOptions {
  std::string file, csv_dir;
};

void run_export(const ExportOptions& o) {
  auto tally = recording::export_csv(o.file, o.csv_dir);
  if (!tally) throw CommandError(tally.error().message);
  uint64_t rows = 0;
  if (!tally->finished)
    std::printf("  the file has no footer (a recording cut short): its records up to the cut\n");
  for (const auto& [topic, n] : tally->rows) rows += n;
  std::printf("%s: %zu channels, %llu rows, %llu images written to %s\n", o.file.c_str(),
              tally->rows.size(), static_cast<unsigned long long>(rows),
              static_cast<unsigned long long>(tally->images), o.csv_dir.c_str());
  if (!tally->finished)
    std::printf("  the file has no footer (a recording cut short): its records up to the cut\n");
  for (const auto& [topic, n] : tally->rows)
    std::printf("  %-22s %8llu rows  %s.csv\n", topic.c_str(), static_cast<unsigned long long>(n),
                recording::csv_name(topic).c_str());
}

}  // namespace

void add_log_command(CLI::App& app) {
  CLI::App* log = app.add_subcommand("log", "Work with recordings (aerie sim/fly --record)");
  log->require_subcommand(1);
  auto o = std::make_shared<ExportOptions>();
  CLI::App* e = log->add_subcommand(
      "export",
      "Write a recording's channels as CSV files, one per channel, for PlotJuggler "
      "and scripts; camera images as files beside them");
  e->add_option("FILE", o->file, "The recording (.mcap)")->required();
  e->add_option("--csv", o->csv_dir, "Directory for the CSV files (created when missing)")
      ->required();
  e->callback([o] { run_export(*o); });
}

}  // namespace aerie::cli
