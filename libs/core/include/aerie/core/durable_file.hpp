#pragma once
/// Files that survive a power loss whole or not at all: the bytes go to a
/// temporary file beside the target, are synced (fsync), the temporary is
/// renamed over the target (atomic within a file system, POSIX rename(2)) and
/// the directory is synced so that the rename itself is on the disk.

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>

#include "aerie/core/result.hpp"

namespace aerie {

/// The temporary file `write_durably` uses for `target` (a leftover of a
/// write cut short is named so, and may be deleted).
[[nodiscard]] std::filesystem::path durable_temporary(const std::filesystem::path& target);
/// True for a name `durable_temporary` makes.
[[nodiscard]] bool is_durable_temporary(const std::filesystem::path& p);

[[nodiscard]] Status write_durably(const std::filesystem::path& target,
                                   std::span<const uint8_t> bytes);
/// Writes all of `bytes` to the open descriptor `fd` (retrying short writes
/// and interrupted calls); `path` names it in the message.
[[nodiscard]] Status write_all(int fd, std::span<const uint8_t> bytes,
                               const std::filesystem::path& path);
/// Syncs the directory `dir` (after a rename or an unlink in it).
[[nodiscard]] Status sync_directory(const std::filesystem::path& dir);

}  // namespace aerie
