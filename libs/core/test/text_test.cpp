#include "aerie/core/text.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace {

std::string hex(const std::string& s) {
  std::string out;
  char b[4];
  for (const unsigned char c : s) {
    std::snprintf(b, sizeof b, "%02x", c);
    out += b;
  }
  return out;
}

std::string run(const std::string& cmd) {
  std::string out;
  FILE* p = ::popen(cmd.c_str(), "r");
  if (p == nullptr) return out;
  std::array<char, 4096> buf{};
  while (const size_t n = std::fread(buf.data(), 1, buf.size(), p)) out.append(buf.data(), n);
  ::pclose(p);
  return out;
}

// What Python's csv module (an independent RFC 4180 reader) reads back from
// our fields: one line per row, each field as hex.
TEST(CsvField, PythonsCsvReaderReadsBackCommasQuotesAndLineBreaks) {
  const std::vector<std::vector<std::string>> rows = {
      {"t_s", "event", "detail"},
      {"1.50", "takeoff_failed", "the estimator did not initialise in 6 attempts, of 10 s"},
      {"2.00", "note", "say \"stop\", then \"go\""},
      {"3.25", "multi", "line one\nline two\r\nline three"},
      {"4.00", "", "\"\""},
      {"5.00", "comma,only", ","},
  };
  const auto path =
      std::filesystem::temp_directory_path() / ("aerie_csv_" + std::to_string(::getpid()) + ".csv");
  std::string expected;
  {
    std::ofstream out(path, std::ios::binary);
    for (const auto& row : rows) {
      for (size_t i = 0; i < row.size(); ++i) {
        out << (i ? "," : "") << aerie::csv_field(row[i]);
        if (i > 0) expected += ' ';
        expected += hex(row[i]);
      }
      out << "\n";
      expected += "\n";
    }
  }
  const std::string got =
      run("python3 -c 'import csv, sys\n"
          "for row in csv.reader(open(sys.argv[1], newline=\"\")):\n"
          "    print(\" \".join(f.encode().hex() for f in row))' " +
          path.string());
  std::filesystem::remove(path);
  EXPECT_EQ(got, expected);
}

TEST(Printable, ControlBytesAndBrokenUtf8AreEscapedAndLongTextCut) {
  EXPECT_EQ(aerie::printable("plain 42"), "plain 42");
  EXPECT_EQ(aerie::printable(std::string("a\0b\x1b[31m", 8)), "a\\x00b\\x1b[31m");
  EXPECT_EQ(aerie::printable("30\xc2\xb0 N"), "30\xc2\xb0 N");  // a valid degree sign stays
  EXPECT_EQ(aerie::printable("\x89PNG\r\n"), "\\x89PNG\\x0d\\x0a");
  EXPECT_EQ(aerie::printable(std::string(100, 'x'), 10), "xxxxxxxxxx...");
}

}  // namespace
