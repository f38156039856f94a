#include "aerie/campaign/flight_table.hpp"

#include <sqlite3.h>

#include <memory>

namespace aerie::campaign {
namespace {

namespace fs = std::filesystem;

// A column name as an SQL identifier: in double quotes, a quote doubled.
std::string identifier(const std::string& name) {
  std::string out = "\"";
  for (const char ch : name) out += ch == '"' ? std::string("\"\"") : std::string(1, ch);
  return out + "\"";
}

struct Closer {
  void operator()(sqlite3* db) const { sqlite3_close(db); }
  void operator()(sqlite3_stmt* st) const { sqlite3_finalize(st); }
};

}  // namespace

Status write_flights_sqlite(const fs::path& file, const CsvTable& table) {
  const fs::path tmp = file.string() + ".tmp";
  std::error_code ec;
  fs::remove(tmp, ec);
  sqlite3* raw = nullptr;
  if (sqlite3_open_v2(tmp.c_str(), &raw, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE, nullptr) !=
      SQLITE_OK) {
    sqlite3_close(raw);
    return Error{tmp.string() + ": cannot create it"};
  }
  const std::unique_ptr<sqlite3, Closer> db(raw);
  const auto fail = [&](const std::string& what) {
    return Error{tmp.string() + ": " + what + ": " + sqlite3_errmsg(db.get())};
  };
  std::vector<bool> numeric(table.header.size(), true);
  for (const auto& row : table.rows) {
    for (size_t c = 0; c < row.size(); ++c) {
      if (!row[c].empty() && !parse_number(row[c])) numeric[c] = false;
    }
  }
  std::string create = "CREATE TABLE flights (", insert = "INSERT INTO flights VALUES (";
  for (size_t c = 0; c < table.header.size(); ++c) {
    create += (c ? ", " : "") + identifier(table.header[c]) + (numeric[c] ? " REAL" : " TEXT");
    insert += c ? ", ?" : "?";
  }
  create += ")";
  insert += ")";
  if (sqlite3_exec(db.get(), create.c_str(), nullptr, nullptr, nullptr) != SQLITE_OK ||
      sqlite3_exec(db.get(), "BEGIN", nullptr, nullptr, nullptr) != SQLITE_OK) {
    return fail("cannot create the table");
  }
  sqlite3_stmt* st_raw = nullptr;
  if (sqlite3_prepare_v2(db.get(), insert.c_str(), -1, &st_raw, nullptr) != SQLITE_OK) {
    return fail("cannot prepare the insert");
  }
  const std::unique_ptr<sqlite3_stmt, Closer> st(st_raw);
  for (const auto& row : table.rows) {
    for (size_t c = 0; c < row.size(); ++c) {
      const int k = static_cast<int>(c) + 1;
      if (row[c].empty()) {
        sqlite3_bind_null(st.get(), k);
      } else if (numeric[c]) {
        sqlite3_bind_double(st.get(), k, std::stod(row[c]));
      } else {
        sqlite3_bind_text(st.get(), k, row[c].c_str(), static_cast<int>(row[c].size()),
                          SQLITE_TRANSIENT);
      }
    }
    if (sqlite3_step(st.get()) != SQLITE_DONE) return fail("cannot insert a flight");
    sqlite3_reset(st.get());
  }
  if (sqlite3_exec(db.get(), "COMMIT", nullptr, nullptr, nullptr) != SQLITE_OK) {
    return fail("cannot commit");
  }
  fs::rename(tmp, file, ec);
  if (ec) return Error{file.string() + ": cannot write it: " + ec.message()};
  return {};
}

}  // namespace aerie::campaign
