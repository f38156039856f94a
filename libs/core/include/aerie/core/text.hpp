#pragma once
/// Text that leaves the program: CSV fields, and pieces of input quoted in
/// error messages.

#include <cstddef>
#include <string>
#include <string_view>

namespace aerie {

/// One CSV field (RFC 4180 §2): quoted, with quotes doubled, when it holds a
/// comma, a quote or a line break; as is otherwise.
[[nodiscard]] std::string csv_field(std::string_view v);

/// A piece of input fit to be quoted in a one-line message: control
/// characters and bytes that are not UTF-8 shown as \xNN, and at most
/// `max_chars` characters, with "..." when cut. Junk files then give a
/// readable sentence, not raw binary on a terminal.
[[nodiscard]] std::string printable(std::string_view v, size_t max_chars = 60);

}  // namespace aerie
