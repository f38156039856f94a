#pragma once
/// Reads an MCAP file from start to end (https://mcap.dev/spec): its
/// schemas, channels and messages in file order, from chunks (zstd or
/// uncompressed) as well as from the data section itself. The file is
/// hostile until checked: every length is checked against what is left of
/// the file (or the chunk) before anything is allocated, each chunk's CRC
/// and the data section's CRC are checked when they are given, and every
/// failure is one sentence with the file and the byte offset.

#include <cstdint>
#include <functional>
#include <string>

#include "aerie/core/result.hpp"
#include "aerie/mcap/writer.hpp"

namespace aerie::mcap {

/// The largest chunk a reader decompresses (a recording's are 4 MiB).
inline constexpr uint64_t kMaxChunkBytes = uint64_t{256} << 20;

struct ReadHandlers {
  std::function<void(const Schema&)> schema;
  std::function<void(const Channel&)> channel;
  /// A message whose channel was given before it (a message on an unknown
  /// channel is an error).
  std::function<void(const Message&)> message;
};

/// What the reader found.
struct ReadTally {
  uint64_t messages = 0, chunks = 0;
  bool has_summary = false;  ///< a Footer pointing at a summary section
  /// The file ends with its Footer: false for a recording cut short (a run
  /// killed), whose records up to the cut are read all the same.
  bool finished = false;
};

[[nodiscard]] Result<ReadTally> read_file(const std::string& path, const ReadHandlers& handlers);

}  // namespace aerie::mcap
