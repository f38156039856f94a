#pragma once
// Runs build/bin/aerie with arguments and captures exit code, stdout and stderr.

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace aerie::testing {

struct RunResult {
  int exit_code = -1;
  std::string out;
  std::string err;
};

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// `args` is passed to the shell as is (quote paths with spaces yourself);
/// `shell_prefix` runs before the program in the same shell (e.g. ulimit).
inline RunResult run_aerie(const std::string& args, const std::string& shell_prefix = "") {
  static int counter = 0;
  const auto dir = std::filesystem::temp_directory_path() /
                   ("aerie_cli_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
  std::filesystem::create_directories(dir);
  const std::string cmd = shell_prefix + std::string(AERIE_BINARY_DIR) + "/bin/aerie " + args +
                          " >" + (dir / "out").string() + " 2>" + (dir / "err").string();
  const int status = std::system(cmd.c_str());
  RunResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = slurp(dir / "out");
  r.err = slurp(dir / "err");
  std::filesystem::remove_all(dir);
  return r;
}

// The rows of a CSV file's text, split at every comma (for the columns the
// tests read, which hold no quoted fields); a line ending in a comma ends
// with an empty cell.
inline std::vector<std::vector<std::string>> csv_rows(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::istringstream l(line);
    for (std::string c; std::getline(l, c, ',');) cells.push_back(c);
    if (!line.empty() && line.back() == ',') cells.emplace_back();
    rows.push_back(cells);
  }
  return rows;
}

inline std::string source_path(const std::string& relative) {
  return std::string(AERIE_SOURCE_DIR) + "/" + relative;
}

}  // namespace aerie::testing
