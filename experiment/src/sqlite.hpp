#pragma once

// A thin RAII layer over the SQLite C API, internal to intervote::experiment.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

struct sqlite3;
struct sqlite3_stmt;

#include "intervote/error.hpp"

namespace intervote::experiment::sql {

// The database stayed locked past the busy timeout.
class Busy : public Error {
 public:
  using Error::Error;
};

class Database {
 public:
  // Opens file; `label` names it in error messages.
  Database(const std::string& file, bool read_only, std::string label);
  ~Database();
  Database(const Database&) = delete;
  Database& operator=(const Database&) = delete;

  sqlite3* handle() const { return db_; }
  const std::string& label() const { return label_; }

  void execute(std::string_view sql);  // statements without results
  std::int64_t pragma_int(std::string_view name);
  std::int64_t last_insert_rowid() const;
  // Throws the Error (InputError for a file that is not a database) for SQLite's result code rc.
  [[noreturn]] void fail(int rc, std::string_view doing) const;

 private:
  sqlite3* db_ = nullptr;
  std::string label_;
};

class Statement {
 public:
  Statement(Database& db, std::string_view sql);
  ~Statement();
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;

  // Binders take 1-based positions, as SQLite does.
  Statement& bind(int i, std::int64_t v);
  Statement& bind(int i, double v);
  Statement& bind(int i, std::string_view v);
  Statement& bind(int i, std::optional<double> v);
  Statement& bind_null(int i);

  bool step();   // true while a row is available
  void run();    // steps to the end
  void reset();  // ready to bind and step again

  bool is_null(int col) const;
  std::int64_t int64(int col) const;
  double real(int col) const;
  std::string text(int col) const;
  std::optional<double> optional_real(int col) const;

 private:
  Database& db_;
  sqlite3_stmt* stmt_ = nullptr;
};

}  // namespace intervote::experiment::sql
