// The schema of every TunnelLab database version, kept forever so older files can be migrated.
#pragma once

#include <SQLiteCpp/Database.h>

namespace tl::db {

// The version this program writes (PRAGMA user_version). History:
//   1  vehicles, calibrations, correction fits, runs, points with their one reduction inline
//   2  reductions in their own table, several per point (reprocessing), one of them current
//   3  BIEM predictions, looked up by vehicle hash, panels, gap/D and pitch
//   4  each prediction's discretization error (Cs, Cm, Cx, Cz; NULL = missing) and how it was had
//   5  the recorder of each run (host, pid, start time)
//   6  calibration and tare sessions as runs (no vehicle) with their points; each point's
//      quality (ok/clipped) and clipped samples per channel; the session a calibration or fit
//      came from
//   7  each reduction's uncertainty budget (reduction_budget)
//   8  a closing zero reading names the opening zero it closes (points.closes_zero_id)
inline constexpr int kSchemaVersion = 8;

// Creates the version-1 tables in an empty database and stamps it as a TunnelLab database of
// version 1 (application_id, meta rows, user_version = 1). A new database is made by this and
// then migrated forward, so a fresh file and an upgraded one have the very same schema.
void create_schema_v1(SQLite::Database& db, const char* program_version);

}  // namespace tl::db
