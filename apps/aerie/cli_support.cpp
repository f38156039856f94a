#include "cli_support.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace aerie::cli {

std::string config_dir() {
  if (const char* env = std::getenv("AERIE_CONFIG_DIR"); env != nullptr && *env != '\0') {
    return env;
  }
  return AERIE_DEFAULT_CONFIG_DIR;
}

std::string config_path(const std::string& relative) {
  return config_dir() + "/" + relative;
}

void write_file_atomically(const std::string& path, const std::string& contents) {
  namespace fs = std::filesystem;
  const fs::path target(path);
  const fs::path tmp = target.string() + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) {
      throw CommandError(path + ": cannot open for writing (" + std::strerror(errno) + ")");
    }
    out << contents;
    out.flush();
    if (!out) {
      const std::string why = std::strerror(errno);
      std::error_code ignored;
      fs::remove(tmp, ignored);
      throw CommandError(path + ": write failed (" + why + ")");
    }
  }
  std::error_code ec;
  fs::rename(tmp, target, ec);
  if (ec) {
    // The reason is kept before the clean-up, which would overwrite it.
    const std::string why = ec.message();
    std::error_code ignored;
    fs::remove(tmp, ignored);
    throw CommandError(path + ": cannot replace the file (" + why + ")");
  }
}

CLI::Validator finite_in(double lo, double hi) {
  return CLI::Validator(
      [lo, hi](const std::string& text) -> std::string {
        char* end = nullptr;
        const double v = std::strtod(text.c_str(), &end);
        if (end == text.c_str() || *end != '\0' || !std::isfinite(v) || v < lo || v > hi) {
          std::ostringstream m;
          m << "expected a number in [" << lo << ", " << hi << "], got '" << text << "'";
          return m.str();
        }
        return "";
      },
      "");
}

}  // namespace aerie::cli
