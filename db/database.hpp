// Opening a TunnelLab database file safely: identity and version checks, pragmas, migrations.
#pragma once

#include <SQLiteCpp/Database.h>

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace tl::db {

// PRAGMA application_id of every TunnelLab database: "TLab" in ASCII.
inline constexpr int kApplicationId = 0x544C6162;

enum class OpenMode {
  ReadWrite,     // an existing TunnelLab database; migrated forward if older
  CreateOrOpen,  // as ReadWrite, but a missing file is created with the current schema
  ReadOnly,      // never writes, never migrates: an older schema is opened as it is
};

enum class Durability {
  // synchronous=FULL in WAL: every commit survives a power cut as well as the death of the
  // process (one fsync per commit, a few ms). The default: a tunnel point takes seconds, so the
  // fsync costs nothing a person can notice, and the last points of a day are never at risk.
  PowerLoss,
  // synchronous=NORMAL in WAL: every commit survives the death of the process (kill -9) because
  // it is in the WAL file before COMMIT returns; a power cut may lose the last commits but never
  // corrupts the file. For bulk writers that can redo their work (benchmarks, tests).
  Process,
};

struct OpenOptions {
  OpenMode mode = OpenMode::ReadWrite;
  Durability durability = Durability::PowerLoss;
  int busy_timeout_ms = 5000;  // how long to wait for another writer before failing
};

// What `tunnellab db check` reports.
struct CheckReport {
  int schema_version = 0;
  std::string integrity;  // "ok" or SQLite's list of problems
  std::vector<std::string> foreign_key_problems;
  std::vector<std::string> checksum_problems;  // stored hashes that no longer match the data
  bool ok() const {
    return integrity == "ok" && foreign_key_problems.empty() && checksum_problems.empty();
  }
};

// An open connection to a TunnelLab database. Opening checks first, through a read-only
// connection, that the file is a TunnelLab database of a schema this program knows; a file that
// is not is refused with tl::StorageError and left byte for byte unchanged.
class Database {
 public:
  explicit Database(std::filesystem::path path, OpenOptions options = {});
  Database(Database&&) noexcept;
  Database& operator=(Database&&) noexcept;
  ~Database();

  const std::filesystem::path& path() const { return path_; }
  int schema_version() const;
  bool read_only() const { return options_.mode == OpenMode::ReadOnly; }

  // Integrity, foreign keys, schema version and stored checksums.
  CheckReport check() const;

  // The underlying SQLiteCpp connection (for the store and the reader).
  SQLite::Database& sql() { return *sql_; }
  const SQLite::Database& sql() const { return *sql_; }

 private:
  std::filesystem::path path_;
  OpenOptions options_;
  std::unique_ptr<SQLite::Database> sql_;
};

// The schema version this program writes (PRAGMA user_version).
int current_schema_version();

// Whether the file begins with SQLite's 16-byte header ("SQLite format 3" and a NUL); false
// when it cannot be read or is shorter. It reads the header only and never opens the database.
bool has_sqlite_header(const std::filesystem::path& path);

}  // namespace tl::db
