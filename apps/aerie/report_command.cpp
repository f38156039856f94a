#include "report_command.hpp"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>

#include "aerie/campaign/report.hpp"
#include "cli_support.hpp"

namespace aerie::cli {
namespace {

namespace fs = std::filesystem;

// The report's script and style: AERIE_REPORT_DIR, else the source tree's.
fs::path report_dir() {
  if (const char* d = std::getenv("AERIE_REPORT_DIR"); d && *d) return d;
  return AERIE_DEFAULT_REPORT_DIR;
}

}  // namespace

std::string write_report(const std::string& dir) {
  auto data = campaign::report_data(dir);
  if (!data) throw CommandError(data.error().message);
  campaign::ReportAssets assets;
  assets.dir = report_dir();
  auto html = campaign::report_html(*data, assets);
  if (!html) throw CommandError(html.error().message);
  const std::string out = (fs::path(dir) / "report.html").string();
  write_file_atomically(out, *html);
  return out;
}

void add_report_command(CLI::App& app) {
  auto dir = std::make_shared<std::string>();
  CLI::App* r = app.add_subcommand(
      "report", "A self-contained HTML page of a run's, a campaign's or a bundle study's results");
  r->add_option("DIR", *dir, "An aerie sim --out, aerie campaign --out or bundle study directory")
      ->required();
  r->callback([dir] { std::printf("%s\n", write_report(*dir).c_str()); });
}

}  // namespace aerie::cli
