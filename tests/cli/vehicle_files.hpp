#pragma once
// Vehicle files for the companion tests: pelican.yaml with one piece of text
// replaced, written to a directory of the test's (its camera file named by
// its absolute path, so that the copy reads the same camera).

#include <filesystem>
#include <fstream>
#include <regex>
#include <string>

#include "run_aerie.hpp"

namespace aerie::testing {

/// pelican.yaml with `from` replaced by `to`, as DIR/vehicle.yaml; empty
/// when `from` is not in it.
inline std::filesystem::path pelican_with(const std::filesystem::path& dir, const std::string& from,
                                          const std::string& to) {
  std::string text = slurp(source_path("config/vehicles/pelican.yaml"));
  text = std::regex_replace(text, std::regex(R"(\.\./cameras/downward\.yaml)"),
                            source_path("config/cameras/downward.yaml"));
  const auto at = text.find(from);
  if (at == std::string::npos) return {};
  text.replace(at, from.size(), to);
  const std::filesystem::path p = dir / "vehicle.yaml";
  std::ofstream(p) << text;
  return p;
}

}  // namespace aerie::testing
