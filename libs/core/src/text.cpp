#include "aerie/core/text.hpp"

#include <cstdio>

namespace aerie {

std::string csv_field(std::string_view v) {
  if (v.find_first_of(",\"\r\n") == std::string_view::npos) return std::string(v);
  std::string q = "\"";
  for (const char c : v) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

namespace {

// The length of the UTF-8 sequence starting at v[i] (RFC 3629 §4), or 0
// when the bytes there are not one (overlong forms are not rejected: they
// are printable either way).
size_t utf8_length(std::string_view v, size_t i) {
  const auto b = static_cast<unsigned char>(v[i]);
  size_t n = 0;
  if (b >= 0xc2 && b <= 0xdf)
    n = 2;
  else if (b >= 0xe0 && b <= 0xef)
    n = 3;
  else if (b >= 0xf0 && b <= 0xf4)
    n = 4;
  else
    return 0;
  if (i + n > v.size()) return 0;
  for (size_t k = 1; k < n; ++k) {
    if ((static_cast<unsigned char>(v[i + k]) & 0xc0) != 0x80) return 0;
  }
  return n;
}

}  // namespace

std::string printable(std::string_view v, size_t max_chars) {
  std::string out;
  size_t chars = 0;
  for (size_t i = 0; i < v.size();) {
    if (chars == max_chars) return out + "...";
    const auto b = static_cast<unsigned char>(v[i]);
    if (b >= 0x20 && b < 0x7f) {
      out += static_cast<char>(b);
      ++i;
    } else if (const size_t n = b >= 0x80 ? utf8_length(v, i) : 0; n > 0) {
      out.append(v.substr(i, n));
      i += n;
    } else {
      char hex[8];
      std::snprintf(hex, sizeof hex, "\\x%02x", b);
      out += hex;
      ++i;
    }
    ++chars;
  }
  return out;
}

}  // namespace aerie
