// The SELECTs that turn rows back into records, shared by the store and the read-only reader.
#pragma once

#include <SQLiteCpp/Database.h>

#include <optional>
#include <vector>

#include "db/records.hpp"

namespace tl::db::queries {

// Each runs on the connection as it is: the caller chooses the transaction around it.
std::optional<VehicleRecord> vehicle(SQLite::Database& db, Id id);
std::optional<VehicleRecord> vehicle_by_hash(SQLite::Database& db, const std::string& sha256);
std::optional<CalibrationRecord> calibration(SQLite::Database& db, Id id);
std::vector<CalibrationRecord> calibrations(SQLite::Database& db);
std::optional<CorrectionFitRecord> fit(SQLite::Database& db, Id id);
std::optional<RunRecord> run(SQLite::Database& db, Id id);
std::vector<RunRecord> runs(SQLite::Database& db);
std::vector<RunSummary> run_summaries(SQLite::Database& db);
std::optional<PointRecord> point(SQLite::Database& db, Id id, bool with_raw);
// Points of a run with sequence > after_sequence, in sequence order.
std::vector<PointRecord> points(SQLite::Database& db, Id run_id, bool with_raw,
                                int after_sequence = 0);
std::optional<ReductionRecord> current_reduction(SQLite::Database& db, Id point_id);
std::vector<ReductionRecord> reductions(SQLite::Database& db, Id point_id);
std::vector<PointWithReduction> reduced_points(SQLite::Database& db, Id run_id,
                                               int after_sequence = 0);
std::optional<PredictionRecord> find_prediction(SQLite::Database& db, const PredictionKey& key);
// Every prediction of a vehicle at a panel count, the newest of each (gap/D, pitch) only, in
// order of pitch, then gap/D.
std::vector<PredictionRecord> predictions(SQLite::Database& db, const std::string& vehicle_sha256,
                                          int panels_nt, int panels_nx);

// The tolerance find_prediction matches gap/D and pitch with.
inline constexpr double kPredictionKeyTolerance = 1e-9;

}  // namespace tl::db::queries
