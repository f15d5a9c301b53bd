// The current schema of the notebook, as SQL.
#include "db/schema.hpp"

#include <SQLiteCpp/Statement.h>
#include <SQLiteCpp/Transaction.h>

#include <string>

#include "db/database.hpp"
#include "db/utc_time.hpp"

namespace tl::db {
namespace {

// Version 1, exactly as it shipped. Never edit: change the schema with a new migration.
// STRICT tables make SQLite refuse a value of the wrong type (a number stored as text).
constexpr const char* kSchemaV1 = R"sql(
CREATE TABLE meta (
  key   TEXT PRIMARY KEY,
  value TEXT NOT NULL
) STRICT;

CREATE TABLE schema_history (
  version         INTEGER PRIMARY KEY,
  applied_utc     TEXT NOT NULL,
  program_version TEXT NOT NULL,
  description     TEXT NOT NULL
) STRICT;

CREATE TABLE vehicles (
  id              INTEGER PRIMARY KEY,
  name            TEXT NOT NULL,
  source_file     TEXT NOT NULL DEFAULT '',
  geometry_text   TEXT NOT NULL,
  geometry_sha256 TEXT NOT NULL UNIQUE CHECK (length(geometry_sha256) = 64),
  frontal_area_m2 REAL NOT NULL CHECK (frontal_area_m2 > 0),
  length_m        REAL NOT NULL CHECK (length_m > 0),
  created_utc     TEXT NOT NULL
) STRICT;

CREATE TABLE calibrations (
  id             INTEGER PRIMARY KEY,
  name           TEXT NOT NULL,
  source_file    TEXT NOT NULL DEFAULT '',
  units          TEXT NOT NULL,
  report_json    TEXT NOT NULL DEFAULT '{}',
  cases_json     TEXT NOT NULL DEFAULT '[]',
  checksum       TEXT NOT NULL CHECK (length(checksum) = 64),
  calibrated_utc TEXT NOT NULL,
  created_utc    TEXT NOT NULL,
  notes          TEXT NOT NULL DEFAULT ''
) STRICT;

-- loads = C * volts: one row per element of the 6x6 matrix C.
CREATE TABLE calibration_matrix (
  calibration_id INTEGER NOT NULL REFERENCES calibrations(id) ON DELETE CASCADE,
  row            INTEGER NOT NULL CHECK (row BETWEEN 0 AND 5),
  col            INTEGER NOT NULL CHECK (col BETWEEN 0 AND 5),
  value          REAL NOT NULL,
  PRIMARY KEY (calibration_id, row, col)
) STRICT, WITHOUT ROWID;

CREATE TABLE correction_fits (
  id          INTEGER PRIMARY KEY,
  kind        TEXT NOT NULL CHECK (kind IN ('window_deflection', 'tunnel_speed', 'zero')),
  model       TEXT NOT NULL,
  data_json   TEXT NOT NULL DEFAULT '[]',
  residual    REAL,
  created_utc TEXT NOT NULL,
  notes       TEXT NOT NULL DEFAULT ''
) STRICT;

CREATE TABLE fit_coefficients (
  fit_id INTEGER NOT NULL REFERENCES correction_fits(id) ON DELETE CASCADE,
  idx    INTEGER NOT NULL CHECK (idx >= 0),
  value  REAL NOT NULL,
  PRIMARY KEY (fit_id, idx)
) STRICT, WITHOUT ROWID;

CREATE TABLE runs (
  id                 INTEGER PRIMARY KEY,
  vehicle_id         INTEGER NOT NULL REFERENCES vehicles(id),
  calibration_id     INTEGER REFERENCES calibrations(id),
  operator_name      TEXT NOT NULL DEFAULT '',
  notes              TEXT NOT NULL DEFAULT '',
  started_utc        TEXT NOT NULL,
  finished_utc       TEXT NOT NULL DEFAULT '',
  configuration_json TEXT NOT NULL DEFAULT '{}',
  device             TEXT NOT NULL DEFAULT '',
  program_version    TEXT NOT NULL,
  status             TEXT NOT NULL CHECK (status IN ('open', 'complete', 'aborted'))
) STRICT;

CREATE TABLE run_fits (
  run_id INTEGER NOT NULL REFERENCES runs(id) ON DELETE CASCADE,
  fit_id INTEGER NOT NULL REFERENCES correction_fits(id),
  PRIMARY KEY (run_id, fit_id)
) STRICT, WITHOUT ROWID;

-- raw: channel_count * scan_count int32 counts, little-endian, scan-major
-- (scan 0 channel 0, scan 0 channel 1, ...); the CHECK makes a truncated blob impossible.
CREATE TABLE points (
  id             INTEGER PRIMARY KEY,
  run_id         INTEGER NOT NULL REFERENCES runs(id) ON DELETE CASCADE,
  sequence       INTEGER NOT NULL CHECK (sequence >= 1),
  kind           TEXT NOT NULL
                 CHECK (kind IN ('zero', 'tare', 'measurement', 'calibration_case')),
  speed_mps      REAL NOT NULL,
  rpm            REAL NOT NULL,
  manometer_h_m  REAL NOT NULL,
  manometer_h0_m REAL NOT NULL,
  height_m       REAL NOT NULL,
  pitch_rad      REAL NOT NULL,
  gap_over_d     REAL NOT NULL,
  acquired_utc   TEXT NOT NULL,
  notes          TEXT NOT NULL DEFAULT '',
  channel_count  INTEGER NOT NULL CHECK (channel_count >= 1),
  scan_count     INTEGER NOT NULL CHECK (scan_count >= 1),
  raw            BLOB NOT NULL CHECK (length(raw) = 4 * channel_count * scan_count),
  calibration_id INTEGER REFERENCES calibrations(id),
  fx REAL, fy REAL, fz REAL, mx REAL, my REAL, mz REAL,
  u_fx REAL, u_fy REAL, u_fz REAL, u_mx REAL, u_my REAL, u_mz REAL,
  cs REAL, u_cs REAL, cx REAL, u_cx REAL, cy REAL, cz REAL, cm REAL, u_cm REAL,
  UNIQUE (run_id, sequence)
) STRICT;

-- volts = volts_offset + volts_per_count * count, per channel of each point.
CREATE TABLE point_channels (
  point_id        INTEGER NOT NULL REFERENCES points(id) ON DELETE CASCADE,
  channel         INTEGER NOT NULL CHECK (channel >= 0),
  mean_v          REAL NOT NULL,
  std_v           REAL NOT NULL,
  volts_per_count REAL NOT NULL,
  volts_offset    REAL NOT NULL,
  PRIMARY KEY (point_id, channel)
) STRICT, WITHOUT ROWID;

CREATE INDEX runs_vehicle ON runs(vehicle_id);
CREATE INDEX points_calibration ON points(calibration_id);
)sql";

}  // namespace

void create_schema_v1(SQLite::Database& db, const char* program_version) {
  SQLite::Transaction transaction(db, SQLite::TransactionBehavior::IMMEDIATE);
  db.exec(kSchemaV1);
  const std::string now = utc_now_iso8601();
  SQLite::Statement meta(db, "INSERT INTO meta(key, value) VALUES (?, ?)");
  for (const auto& [key, value] : {std::pair<const char*, std::string>{"application", "TunnelLab"},
                                   {"created_utc", now},
                                   {"created_by", std::string("tunnellab ") + program_version}}) {
    meta.bind(1, key);
    meta.bind(2, value);
    meta.exec();
    meta.reset();
  }
  SQLite::Statement history(db,
                            "INSERT INTO schema_history(version, applied_utc, program_version, "
                            "description) VALUES (1, ?, ?, 'created')");
  history.bind(1, now);
  history.bind(2, program_version);
  history.exec();
  // Pragmas take no bound parameters; these are constants of this program.
  db.exec("PRAGMA application_id = " + std::to_string(kApplicationId));
  db.exec("PRAGMA user_version = 1");
  transaction.commit();
}

}  // namespace tl::db
