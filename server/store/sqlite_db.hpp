#pragma once
// A thin RAII layer over the SQLite C API: a connection, prepared statements with typed binds, and
// an IMMEDIATE transaction that rolls back unless committed. Each thread of the daemon opens its
// own Database (SQLite connections are not shared between threads here); WAL mode lets readers
// run beside the one writer, and busy_timeout makes a writer wait for another instead of failing.
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

struct sqlite3;
struct sqlite3_stmt;

namespace ghostflow::server {

class SqliteError : public std::runtime_error {
 public:
  // `code`: SQLite's primary result code (SQLITE_FULL, SQLITE_BUSY, ...); 0 when not known.
  explicit SqliteError(const std::string& what, int code = 0) : std::runtime_error(what), code_(code) {}
  int code() const { return code_; }
  // The disk (or its quota) is full: a pause until space is freed, not a fault of the job.
  bool disk_full() const;

 private:
  int code_;
};

// Bytes bound as a BLOB rather than TEXT (binary, NULs included). Bound without a copy: the bytes
// must live until the statement has run (or is bound again).
struct Blob {
  std::string_view bytes;
};

class Statement {
 public:
  Statement(sqlite3* db, std::string_view sql);
  ~Statement();
  Statement(Statement&& other) noexcept;
  Statement& operator=(Statement&&) = delete;
  Statement(const Statement&) = delete;

  // Parameters count from 1, as in SQLite. A nullopt binds NULL.
  Statement& bind(int i, long long v);
  Statement& bind(int i, int v) { return bind(i, static_cast<long long>(v)); }
  Statement& bind(int i, long v) { return bind(i, static_cast<long long>(v)); }
  Statement& bind(int i, double v);
  Statement& bind(int i, std::string_view v);
  Statement& bind(int i, const std::string& v) { return bind(i, std::string_view(v)); }
  Statement& bind(int i, const char* v) { return bind(i, std::string_view(v)); }
  Statement& bind(int i, std::nullopt_t);
  Statement& bind(int i, Blob v);
  template <class T>
  Statement& bind(int i, const std::optional<T>& v) {
    return v ? bind(i, *v) : bind(i, std::nullopt);
  }
  // Binds every argument in order: bind_all(a, b) binds ?1 = a, ?2 = b.
  template <class... Args>
  Statement& bind_all(const Args&... args) {
    int i = 0;
    (bind(++i, args), ...);
    return *this;
  }

  // Runs to the next row: true if there is one, false when done.
  bool step();
  // Runs a statement that returns no rows.
  void run();
  // Ready to run again with new binds.
  void reset();

  bool is_null(int col) const;
  long long integer(int col) const;
  double real(int col) const;
  std::string text(int col) const;
  std::string blob(int col) const;
  std::optional<double> optional_real(int col) const;
  std::optional<std::string> optional_text(int col) const;

 private:
  sqlite3* db_;
  sqlite3_stmt* stmt_ = nullptr;
};

// How hard a connection's commits push to the disk. Both survive a crash of the daemon; `full`
// also survives a power cut (fsync on every commit), `normal` only up to the last WAL checkpoint.
enum class Durability { full, normal };

class Database {
 public:
  // Opens (creating if needed) the database file with WAL journaling, foreign keys and a busy
  // timeout.
  explicit Database(const std::filesystem::path& file, Durability durability = Durability::full);
  ~Database();
  Database(const Database&) = delete;
  Database& operator=(const Database&) = delete;

  void exec(std::string_view sql);  // one or more statements, no results
  Statement prepare(std::string_view sql) { return Statement(db_, sql); }
  long long last_insert_rowid() const;
  int changes() const;  // rows changed by the last statement
  long long scalar(std::string_view sql);  // first column of the first row (e.g. PRAGMA user_version)

 private:
  sqlite3* db_ = nullptr;
};

// BEGIN IMMEDIATE takes the write lock at once: two writers then queue on busy_timeout instead of
// deadlocking when both try to upgrade a read transaction.
class Transaction {
 public:
  explicit Transaction(Database& db);
  ~Transaction();  // rolls back if not committed (an exception is on its way)
  Transaction(const Transaction&) = delete;
  Transaction& operator=(const Transaction&) = delete;
  void commit();

 private:
  Database& db_;
  bool done_ = false;
};

}  // namespace ghostflow::server
