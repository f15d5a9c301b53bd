// Bringing an older notebook up to the current schema, one version at a time, in a transaction.
#include "db/migrations.hpp"

#include <SQLiteCpp/Statement.h>
#include <SQLiteCpp/Transaction.h>

#include <string>

#include "common/error.hpp"
#include "common/version.hpp"
#include "db/schema.hpp"
#include "db/utc_time.hpp"

namespace tl::db {
namespace {

// v1 -> v2: a point may have several reductions (reprocessing with another calibration keeps
// the old one). The one inline reduction of each v1 point becomes its current reduction; the
// points table is rebuilt without the reduced columns (SQLite cannot drop a column that is a
// foreign key, so this is the documented create-copy-drop-rename procedure).
constexpr const char* kV1ToV2 = R"sql(
CREATE TABLE reductions (
  id              INTEGER PRIMARY KEY,
  point_id        INTEGER NOT NULL REFERENCES points(id) ON DELETE CASCADE,
  calibration_id  INTEGER REFERENCES calibrations(id),
  zero_point_id   INTEGER REFERENCES points(id),
  fx REAL NOT NULL, fy REAL NOT NULL, fz REAL NOT NULL,
  mx REAL NOT NULL, my REAL NOT NULL, mz REAL NOT NULL,
  u_fx REAL, u_fy REAL, u_fz REAL, u_mx REAL, u_my REAL, u_mz REAL,
  speed_mps       REAL,
  density_kgm3    REAL,
  cs REAL, u_cs REAL, cx REAL, u_cx REAL, cy REAL, u_cy REAL,
  cz REAL, u_cz REAL, cm REAL, u_cm REAL,
  created_utc     TEXT NOT NULL,
  program_version TEXT NOT NULL,
  is_current      INTEGER NOT NULL CHECK (is_current IN (0, 1)),
  notes           TEXT NOT NULL DEFAULT ''
) STRICT;

CREATE TABLE reduction_fits (
  reduction_id INTEGER NOT NULL REFERENCES reductions(id) ON DELETE CASCADE,
  fit_id       INTEGER NOT NULL REFERENCES correction_fits(id),
  PRIMARY KEY (reduction_id, fit_id)
) STRICT, WITHOUT ROWID;

INSERT INTO reductions (point_id, calibration_id, zero_point_id, fx, fy, fz, mx, my, mz,
                        u_fx, u_fy, u_fz, u_mx, u_my, u_mz, speed_mps, density_kgm3,
                        cs, u_cs, cx, u_cx, cy, u_cy, cz, u_cz, cm, u_cm,
                        created_utc, program_version, is_current, notes)
  SELECT id, calibration_id, NULL, fx, fy, fz, mx, my, mz,
         u_fx, u_fy, u_fz, u_mx, u_my, u_mz, speed_mps, NULL,
         cs, u_cs, cx, u_cx, cy, NULL, cz, NULL, cm, u_cm,
         acquired_utc, 'schema v1', 1, 'moved from the points table by the v1 to v2 migration'
  FROM points WHERE fx IS NOT NULL ORDER BY id;

-- v1 reduced every point of a run with the run's fits.
INSERT INTO reduction_fits (reduction_id, fit_id)
  SELECT r.id, rf.fit_id FROM reductions r
  JOIN points p ON p.id = r.point_id
  JOIN run_fits rf ON rf.run_id = p.run_id;

CREATE TABLE points_v2 (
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
  UNIQUE (run_id, sequence)
) STRICT;

INSERT INTO points_v2 (id, run_id, sequence, kind, speed_mps, rpm, manometer_h_m, manometer_h0_m,
                       height_m, pitch_rad, gap_over_d, acquired_utc, notes, channel_count,
                       scan_count, raw)
  SELECT id, run_id, sequence, kind, speed_mps, rpm, manometer_h_m, manometer_h0_m,
         height_m, pitch_rad, gap_over_d, acquired_utc, notes, channel_count, scan_count, raw
  FROM points;

DROP TABLE points;
ALTER TABLE points_v2 RENAME TO points;

CREATE INDEX reductions_point ON reductions(point_id);
CREATE UNIQUE INDEX reductions_one_current ON reductions(point_id) WHERE is_current = 1;
CREATE INDEX reductions_calibration ON reductions(calibration_id);
)sql";

// v2 -> v3: BIEM predictions, computed once per configuration and looked up afterwards.
constexpr const char* kV2ToV3 = R"sql(
CREATE TABLE predictions (
  id              INTEGER PRIMARY KEY,
  vehicle_sha256  TEXT NOT NULL REFERENCES vehicles(geometry_sha256),
  panels_nt       INTEGER NOT NULL CHECK (panels_nt >= 1),
  panels_nx       INTEGER NOT NULL CHECK (panels_nx >= 1),
  gap_over_d      REAL NOT NULL,
  pitch_rad       REAL NOT NULL,
  cs REAL, cm REAL, cx REAL, cy REAL, cz REAL,
  added_mass_json TEXT NOT NULL DEFAULT '{}',
  solve_seconds   REAL,
  timing_json     TEXT NOT NULL DEFAULT '{}',
  program_version TEXT NOT NULL,
  created_utc     TEXT NOT NULL
) STRICT;

CREATE INDEX predictions_lookup
  ON predictions(vehicle_sha256, panels_nt, panels_nx, gap_over_d, pitch_rad);
)sql";

// v3 -> v4: each prediction's discretization error beside its coefficients, in their units.
// A prediction stored before has none: NULL, read back as missing, never made up.
constexpr const char* kV3ToV4 = R"sql(
ALTER TABLE predictions ADD COLUMN cs_error REAL CHECK (cs_error >= 0);
ALTER TABLE predictions ADD COLUMN cm_error REAL CHECK (cm_error >= 0);
ALTER TABLE predictions ADD COLUMN cx_error REAL CHECK (cx_error >= 0);
ALTER TABLE predictions ADD COLUMN cz_error REAL CHECK (cz_error >= 0);
ALTER TABLE predictions ADD COLUMN error_method TEXT NOT NULL DEFAULT '';
)sql";

// v4 -> v5: the process recording a run (db/recorder.hpp), so that a run whose recorder died
// is told from one being recorded. A run recorded before has none: '' (unknown).
constexpr const char* kV4ToV5 = R"sql(
ALTER TABLE runs ADD COLUMN recorder TEXT NOT NULL DEFAULT '';
)sql";

// v5 -> v6: calibration and tare sessions are runs too (no vehicle), so that each of their
// readings is stored as it is taken, raw scans kept, and a stopped session can go on; a point
// says whether its samples clipped. The runs table is rebuilt (SQLite cannot drop a NOT NULL)
// by the documented create-copy-drop-rename procedure, foreign keys off (migrate() checks them
// after). A point stored before with the recorder's "out of range" note is marked clipped; its
// per-channel counts were not kept (NULL: unknown).
constexpr const char* kV5ToV6 = R"sql(
CREATE TABLE runs_v6 (
  id                 INTEGER PRIMARY KEY,
  kind               TEXT NOT NULL DEFAULT 'measurement'
                     CHECK (kind IN ('measurement', 'calibration', 'tare')),
  vehicle_id         INTEGER REFERENCES vehicles(id),
  calibration_id     INTEGER REFERENCES calibrations(id),
  operator_name      TEXT NOT NULL DEFAULT '',
  notes              TEXT NOT NULL DEFAULT '',
  started_utc        TEXT NOT NULL,
  finished_utc       TEXT NOT NULL DEFAULT '',
  configuration_json TEXT NOT NULL DEFAULT '{}',
  device             TEXT NOT NULL DEFAULT '',
  program_version    TEXT NOT NULL,
  status             TEXT NOT NULL CHECK (status IN ('open', 'complete', 'aborted')),
  recorder           TEXT NOT NULL DEFAULT '',
  CHECK ((kind = 'measurement') = (vehicle_id IS NOT NULL))
) STRICT;

INSERT INTO runs_v6 (id, kind, vehicle_id, calibration_id, operator_name, notes, started_utc,
                     finished_utc, configuration_json, device, program_version, status, recorder)
  SELECT id, 'measurement', vehicle_id, calibration_id, operator_name, notes, started_utc,
         finished_utc, configuration_json, device, program_version, status, recorder
  FROM runs;

DROP TABLE runs;
ALTER TABLE runs_v6 RENAME TO runs;
CREATE INDEX runs_vehicle ON runs(vehicle_id);

ALTER TABLE points ADD COLUMN quality TEXT NOT NULL DEFAULT 'ok'
  CHECK (quality IN ('ok', 'clipped'));
UPDATE points SET quality = 'clipped'
  WHERE notes LIKE '%samples out of range (converter saturated)%';
ALTER TABLE point_channels ADD COLUMN clipped INTEGER CHECK (clipped >= 0);

ALTER TABLE calibrations ADD COLUMN session_run_id INTEGER REFERENCES runs(id);
ALTER TABLE correction_fits ADD COLUMN session_run_id INTEGER REFERENCES runs(id);
)sql";

// v6 -> v7: each reduction's uncertainty budget (docs/uncertainty.md), one row per source:
// its standard uncertainty u (k = 1) in `unit` and its contribution |c|·u to each coefficient's
// standard uncertainty; reductions.u_cs ... u_cm are the root sum of the contributions. The
// reductions stored before have none (their sigmas stay as they were computed).
constexpr const char* kV6ToV7 = R"sql(
CREATE TABLE reduction_budget (
  reduction_id INTEGER NOT NULL REFERENCES reductions(id) ON DELETE CASCADE,
  position     INTEGER NOT NULL CHECK (position >= 1),
  source       TEXT NOT NULL,
  description  TEXT NOT NULL,
  u            REAL NOT NULL CHECK (u >= 0),
  unit         TEXT NOT NULL,
  distribution TEXT NOT NULL CHECK (distribution IN ('normal', 'rectangular')),
  u_cs REAL NOT NULL CHECK (u_cs >= 0), u_cx REAL NOT NULL CHECK (u_cx >= 0),
  u_cy REAL NOT NULL CHECK (u_cy >= 0), u_cz REAL NOT NULL CHECK (u_cz >= 0),
  u_cm REAL NOT NULL CHECK (u_cm >= 0),
  PRIMARY KEY (reduction_id, source)
) STRICT, WITHOUT ROWID;
)sql";

// v7 -> v8: a zero reading that closes another (taken at the end of the tare or of a model
// position, the tunnel stopped again) names the opening zero it closes; the drift between the
// two is then measured (docs/sessions.md, "The closing zero reading"). Opening zeros and every
// point stored before have NULL.
constexpr const char* kV7ToV8 = R"sql(
ALTER TABLE points ADD COLUMN closes_zero_id INTEGER
  REFERENCES points(id) ON DELETE CASCADE
  CHECK (closes_zero_id IS NULL OR kind = 'zero');
)sql";

struct Step {
  int to;
  const char* description;
  const char* sql;
};

constexpr Step kSteps[] = {
    {2, "reductions in their own table, several per point", kV1ToV2},
    {3, "BIEM predictions", kV2ToV3},
    {4, "each prediction's discretization error", kV3ToV4},
    {5, "the recorder of each run", kV4ToV5},
    {6, "calibration and tare sessions as runs; clipped points", kV5ToV6},
    {7, "each reduction's uncertainty budget", kV6ToV7},
    {8, "a closing zero reading names the zero it closes", kV7ToV8},
};
static_assert(sizeof kSteps / sizeof kSteps[0] == kSchemaVersion - 1,
              "one migration step per schema version after the first");

int user_version(SQLite::Database& db) { return db.execAndGet("PRAGMA user_version").getInt(); }

}  // namespace

void migrate(SQLite::Database& db, const std::filesystem::path& file, int target) {
  for (const Step& step : kSteps) {
    if (step.to > target) break;
    if (user_version(db) >= step.to) continue;
    try {
      // Foreign-key enforcement cannot change inside a transaction; it is off only for the
      // rebuild, and foreign_key_check below proves nothing was left dangling.
      db.exec("PRAGMA foreign_keys = OFF");
      {
        SQLite::Transaction transaction(db, SQLite::TransactionBehavior::IMMEDIATE);
        // Another process may have migrated between our check and our write lock.
        if (user_version(db) != step.to - 1) {
          db.exec("PRAGMA foreign_keys = ON");
          continue;  // the transaction rolls back: nothing was written
        }
        db.exec(step.sql);
        SQLite::Statement fk(db, "PRAGMA foreign_key_check");
        if (fk.executeStep())
          throw tl::StorageError("foreign_key_check found a row of table '" +
                                 fk.getColumn(0).getString() + "' without its parent");
        SQLite::Statement history(db,
                                  "INSERT INTO schema_history(version, applied_utc, "
                                  "program_version, description) VALUES (?, ?, ?, ?)");
        history.bind(1, step.to);
        history.bind(2, utc_now_iso8601());
        history.bind(3, tl::kVersion);
        history.bind(4, step.description);
        history.exec();
        db.exec("PRAGMA user_version = " + std::to_string(step.to));
        transaction.commit();
      }
      db.exec("PRAGMA foreign_keys = ON");
    } catch (const std::exception& e) {
      try {
        db.exec("PRAGMA foreign_keys = ON");
      } catch (...) {
      }
      throw tl::StorageError(file.string() + ": migrating the schema from version " +
                             std::to_string(step.to - 1) + " to " + std::to_string(step.to) +
                             " failed, the file is left at version " + std::to_string(step.to - 1) +
                             ": " + e.what());
    }
  }
}

}  // namespace tl::db
