// A calibration or tare session as a stored run: begun before its first reading, each reading
// stored as it is taken, and found again when `record` is run once more on the same script.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "common/load.hpp"
#include "db/records.hpp"
#include "db/store.hpp"

namespace tl::session {

// What makes two sessions the same: the kind, the script's path and a SHA-256 of everything the
// readings depend on (the script's text, the schedule's text or the calibration used, the
// samples per point). A session is continued only when all of it is unchanged.
struct SessionPlan {
  db::RunKind kind = db::RunKind::Calibration;
  std::string script;  // absolute path of the script
  std::string plan_sha256;
  int planned = 0;  // load cases or speeds
  std::optional<db::Id> calibration_id;  // a tare's calibration
};

// The SHA-256 of the texts a session's readings depend on, in order.
std::string plan_hash(const std::vector<std::string>& parts);

// The stopped session of this plan this process has taken up again (db::Store::resume_run),
// with its stored points in sequence order; nothing when there is none to continue.
struct ResumedSession {
  db::Id run_id = 0;
  std::vector<db::PointRecord> points;  // raw counts not read
};
std::optional<ResumedSession> resume_session(db::Store& store, const SessionPlan& plan);

// What a continued session already has: the last sequence number, the (opening) zero reading in
// force and each reading of `kind` taken after a zero, at most `planned` of them. A clipped point
// is skipped: the session stopped there, and it is taken again. A closing zero reading of an
// earlier attempt is not the zero in force: the session takes its own at its end.
struct TakenReadings {
  int last_sequence = 0;
  std::optional<db::PointRecord> zero;
  std::vector<db::PointRecord> readings;
};
TakenReadings taken_readings(const ResumedSession& session, db::PointKind kind,
                             std::size_t planned);

// A new session run of this plan (status open).
db::Id begin_session(db::Store& store, const SessionPlan& plan, const std::string& operator_name,
                     const std::string& notes, const std::string& device);

// The six load-cell means of a stored point (the volts the session reduced when it took it).
Load6 stored_cells(const db::PointRecord& point);

}  // namespace tl::session
