// SPDX-License-Identifier: MIT
#pragma once

// Small RAII helpers over the SQLite C API: owned handles for sqlite3 and
// sqlite3_stmt, and Query, a prepared statement in use that binds, steps and
// resets itself on scope exit. Nothing here throws: every failure is an SQLite
// result code the caller decides about.

#include <sqlite3.h>

#include <cstdint>
#include <memory>
#include <string_view>

namespace aerocalc::server::sqlite {

struct CloseConnection {
  void operator()(sqlite3* db) const noexcept { sqlite3_close_v2(db); }
};
using ConnectionHandle = std::unique_ptr<sqlite3, CloseConnection>;

struct FinalizeStatement {
  void operator()(sqlite3_stmt* stmt) const noexcept { sqlite3_finalize(stmt); }
};
using StatementHandle = std::unique_ptr<sqlite3_stmt, FinalizeStatement>;

/// A prepared statement (owned elsewhere, e.g. a connection's statement cache)
/// in use by one caller. Binds do not copy: the bound bytes must outlive the
/// Query (SQLITE_STATIC). The destructor resets the statement and clears its
/// bindings, so the cached statement is ready for the next user and holds no
/// read transaction open. A Query made from a failed prepare carries that
/// result code and returns it from step().
class Query {
 public:
  Query(sqlite3_stmt* stmt, int prepare_rc) noexcept
      : stmt_(stmt), rc_(stmt == nullptr && prepare_rc == SQLITE_OK ? SQLITE_MISUSE : prepare_rc) {}
  ~Query() {
    if (stmt_ != nullptr) {
      sqlite3_reset(stmt_);
      sqlite3_clear_bindings(stmt_);
    }
  }
  Query(const Query&) = delete;
  Query& operator=(const Query&) = delete;
  Query(Query&& other) noexcept : stmt_(other.stmt_), rc_(other.rc_) { other.stmt_ = nullptr; }
  Query& operator=(Query&&) = delete;

  /// Bind parameter `index` (1-based, as ?1 in the SQL).
  Query& bind(int index, std::int64_t value) noexcept {
    if (ok()) keep(sqlite3_bind_int64(stmt_, index, value));
    return *this;
  }
  Query& bind_text(int index, std::string_view value) noexcept {
    if (ok()) keep(sqlite3_bind_text64(stmt_, index, non_null(value), value.size(), kStatic, SQLITE_UTF8));
    return *this;
  }
  /// Binds a zero-length blob (not NULL) for an empty view.
  Query& bind_blob(int index, std::string_view value) noexcept {
    if (ok()) keep(sqlite3_bind_blob64(stmt_, index, non_null(value), value.size(), kStatic));
    return *this;
  }

  /// SQLITE_ROW, SQLITE_DONE, or the error (of this step, or of the prepare
  /// or a bind before it).
  int step() noexcept {
    if (!ok()) return rc_;
    const int rc = sqlite3_step(stmt_);
    if (rc != SQLITE_ROW && rc != SQLITE_DONE) rc_ = rc;
    return rc;
  }
  /// Step to the end: SQLITE_OK when it completed, else the error.
  int run() noexcept {
    int rc = SQLITE_ROW;
    while (rc == SQLITE_ROW) rc = step();
    return rc == SQLITE_DONE ? SQLITE_OK : rc;
  }

  /// Columns of the current row (0-based). Views stay valid until the next
  /// step or the end of the Query.
  std::int64_t int64(int column) const noexcept { return sqlite3_column_int64(stmt_, column); }
  std::string_view text(int column) const noexcept {
    const auto* p = sqlite3_column_text(stmt_, column);
    const int n = sqlite3_column_bytes(stmt_, column);
    return p == nullptr ? std::string_view{} : std::string_view(reinterpret_cast<const char*>(p), static_cast<std::size_t>(n));
  }
  std::string_view blob(int column) const noexcept {
    const void* p = sqlite3_column_blob(stmt_, column);
    const int n = sqlite3_column_bytes(stmt_, column);
    return p == nullptr ? std::string_view{} : std::string_view(static_cast<const char*>(p), static_cast<std::size_t>(n));
  }

 private:
  // SQLITE_STATIC is an old-style cast in a macro; this is the same value.
  static inline const sqlite3_destructor_type kStatic = nullptr;

  bool ok() const noexcept { return stmt_ != nullptr && rc_ == SQLITE_OK; }
  void keep(int rc) noexcept {
    if (rc != SQLITE_OK) rc_ = rc;
  }
  // A null pointer would bind SQL NULL; an empty body must stay a blob.
  static const char* non_null(std::string_view v) noexcept { return v.data() != nullptr ? v.data() : ""; }

  sqlite3_stmt* stmt_;
  int rc_;
};

}  // namespace aerocalc::server::sqlite
