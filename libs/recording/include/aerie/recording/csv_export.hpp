#pragma once
/// `aerie log export FILE.mcap --csv DIR` (docs/recording.md): one CSV file
/// per channel of JSON messages, for PlotJuggler and for scripts.
///
/// Each file is named after its topic ("/truth/pose" -> truth_pose.csv).
/// Its columns are `log_time_s`, then every leaf of the messages' JSON by
/// its dotted path (`pose.position.x`, `rpm.0`), in the order they first
/// appear; a message without a column leaves it empty. A CompressedImage's
/// `data` is written to `<topic>/<log time in ns>.<format>` beside it, and
/// its column holds that file's name.

#include <cstdint>
#include <map>
#include <string>

#include "aerie/core/result.hpp"

namespace aerie::recording {

struct ExportTally {
  std::map<std::string, uint64_t> rows;  ///< per topic
  uint64_t images = 0;
  bool finished = true;  ///< false: the file has no footer (cut short); what it holds was exported
};

/// DIR is created when missing; files of the same name in it are replaced.
/// Messages that are not JSON objects are an error naming the topic and the
/// message's log time.
[[nodiscard]] Result<ExportTally> export_csv(const std::string& mcap_path, const std::string& dir);

/// The CSV file name of a topic: its characters other than letters, digits,
/// '-' and '_' as '_', the leading ones dropped.
[[nodiscard]] std::string csv_name(const std::string& topic);

}  // namespace aerie::recording
