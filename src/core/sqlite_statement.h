#pragma once
// A prepared SQLite statement with typed binds and column reads, shared by the database's
// source files (internal to core).
#include <sqlite3.h>

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "benthic/core/error.h"
#include "benthic/core/ids.h"

namespace benthic::internal {

// Throws the error class (core/error.h) of SQLite's result `rc` on `db`, naming the database at
// `path`: EnvironmentError for a full disk, an I/O error, a read-only or unopenable file, no
// permission, a lock another process holds; BadInput for a corrupt file or not a database;
// InternalError (a bug: a bad statement, a broken constraint) for the rest. `doing` says what
// failed ("SQLite", "SQL error ... in: <sql>").
[[noreturn]] inline void ThrowSqliteError(sqlite3* db, int rc, const std::string& path,
                                          const std::string& doing) {
  const std::string reason = db ? sqlite3_errmsg(db) : sqlite3_errstr(rc);
  switch (rc & 0xff) {
    case SQLITE_FULL:
    case SQLITE_IOERR:
    case SQLITE_READONLY:
    case SQLITE_CANTOPEN:
    case SQLITE_PERM:
    case SQLITE_NOMEM:
    case SQLITE_BUSY:
    case SQLITE_LOCKED:
      throw EnvironmentError(path + ": " + reason);
    case SQLITE_CORRUPT:
    case SQLITE_NOTADB:
      throw BadInput(path + ": the database is damaged (" + reason + "): restore it from a "
                     "backup, or make the project again with benthic-init");
    default:
      throw InternalError(path + ": " + doing + ": " + reason);
  }
}

// One prepared statement; finalized on destruction.
class Statement {
 public:
  Statement(sqlite3* db, const std::string& sql, const std::string& path) : db_(db), path_(path) {
    const int rc = sqlite3_prepare_v2(db, sql.c_str(), -1, &stmt_, nullptr);
    if (rc != SQLITE_OK) ThrowSqliteError(db, rc, path, "SQL error in: " + sql);
  }
  ~Statement() { sqlite3_finalize(stmt_); }
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;

  Statement& Bind(int i, std::int64_t v) { return Check(sqlite3_bind_int64(stmt_, i, v)); }
  Statement& Bind(int i, double v) { return Check(sqlite3_bind_double(stmt_, i, v)); }
  Statement& Bind(int i, const std::string& v) {
    return Check(sqlite3_bind_text(stmt_, i, v.c_str(), static_cast<int>(v.size()),
                                   SQLITE_TRANSIENT));
  }
  Statement& BindBlob(int i, const void* data, std::size_t bytes) {
    return Check(sqlite3_bind_blob64(stmt_, i, data, bytes, SQLITE_TRANSIENT));
  }
  Statement& BindNull(int i) { return Check(sqlite3_bind_null(stmt_, i)); }
  template <typename Tag>
  Statement& BindId(int i, Id<Tag> id) {
    return id.Valid() ? Bind(i, id.value) : BindNull(i);
  }

  // True while there is a row to read.
  bool Step() {
    const int rc = sqlite3_step(stmt_);
    if (rc == SQLITE_ROW) return true;
    if (rc == SQLITE_DONE) return false;
    ThrowSqliteError(db_, rc, path_, "SQLite");
  }
  void Run() {
    while (Step()) {
    }
  }

  std::int64_t Int(int col) const { return sqlite3_column_int64(stmt_, col); }
  double Real(int col) const { return sqlite3_column_double(stmt_, col); }
  bool IsNull(int col) const { return sqlite3_column_type(stmt_, col) == SQLITE_NULL; }
  std::string Text(int col) const {
    const auto* text = sqlite3_column_text(stmt_, col);
    return text ? reinterpret_cast<const char*>(text) : "";
  }
  template <typename T>
  std::vector<T> Blob(int col) const {
    const int bytes = sqlite3_column_bytes(stmt_, col);
    std::vector<T> out(static_cast<std::size_t>(bytes) / sizeof(T));
    if (bytes > 0) std::memcpy(out.data(), sqlite3_column_blob(stmt_, col), out.size() * sizeof(T));
    return out;
  }
  template <typename Tag>
  Id<Tag> IdAt(int col) const {
    return IsNull(col) ? Id<Tag>() : Id<Tag>(Int(col));
  }

 private:
  Statement& Check(int rc) {
    if (rc != SQLITE_OK) ThrowSqliteError(db_, rc, path_, "SQLite bind");
    return *this;
  }
  sqlite3* db_;
  sqlite3_stmt* stmt_ = nullptr;
  const std::string& path_;
};

}  // namespace benthic::internal
