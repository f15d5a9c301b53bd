// The one way the store and the reader touch SQLite: a body run in one transaction, its failure
// a tl::StorageError naming the file and what was being done.
#pragma once

#include <SQLiteCpp/Transaction.h>

#include <exception>
#include <string>
#include <utility>

#include "db/database.hpp"
#include "db/sql_values.hpp"

namespace tl::db {

template <typename F>
auto in_transaction(Database& db, SQLite::TransactionBehavior behavior, const std::string& doing,
                    F&& body) {
  try {
    SQLite::Transaction transaction(db.sql(), behavior);
    auto result = body(db.sql());
    transaction.commit();
    return result;
  } catch (const std::exception& e) {
    throw_storage_error(db.path(), doing, e);
  }
}

// A write: the write lock is taken at BEGIN (IMMEDIATE), so a second writer waits
// (busy_timeout) there instead of failing half-way with SQLITE_BUSY; all of it is stored or none.
template <typename F>
auto in_write(Database& db, const std::string& doing, F&& body) {
  return in_transaction(db, SQLite::TransactionBehavior::IMMEDIATE, doing, std::forward<F>(body));
}

// A read: SQLite pins one snapshot of the WAL at the first SELECT and releases it at COMMIT, so
// the body sees one instant and holds nothing afterwards.
template <typename F>
auto in_snapshot(Database& db, const std::string& doing, F&& body) {
  return in_transaction(db, SQLite::TransactionBehavior::DEFERRED, doing, std::forward<F>(body));
}

}  // namespace tl::db
