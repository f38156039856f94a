#pragma once
/// A per-process scratch folder that mirrors config/: the loaders read files,
/// so a target writes its input where a real file would be, next to links to
/// the shipped files it may refer to (`../vehicles/pelican.yaml`, ...).

#include <cstddef>
#include <cstdint>
#include <string>

namespace aerie::fuzz {

/// The scratch folder (created on first use, removed at exit):
///   <tmp>/aerie-fuzz-<pid>/{vehicles,missions,bundles,cameras,scenarios}/
/// each holding links to the files of the same folder of config/.
[[nodiscard]] const std::string& scratch_dir();

/// Writes `data` to `<scratch>/<folder>/<name>` (replacing it) and returns the path.
std::string write_input(const std::string& folder, const std::string& name, const uint8_t* data,
                        size_t size);

/// A file of the source tree's config/ folder, e.g. "vehicles/pelican.yaml".
[[nodiscard]] std::string config_file(const std::string& relative);

}  // namespace aerie::fuzz
