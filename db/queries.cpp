// The SELECTs the store and the reader share, and turning their rows into records.
#include "db/queries.hpp"

#include <SQLiteCpp/Statement.h>

#include <cmath>

#include "db/raw_blob.hpp"
#include "db/sql_values.hpp"

namespace tl::db::queries {
namespace {

std::vector<Id> ids(SQLite::Database& db, const char* sql, Id key) {
  SQLite::Statement s(db, sql);
  s.bind(1, static_cast<std::int64_t>(key));
  std::vector<Id> out;
  while (s.executeStep()) out.push_back(s.getColumn(0).getInt64());
  return out;
}

constexpr const char* kVehicleColumns =
    "SELECT id, name, source_file, geometry_text, geometry_sha256, frontal_area_m2, length_m, "
    "created_utc FROM vehicles ";

VehicleRecord read_vehicle(SQLite::Statement& s) {
  VehicleRecord v;
  v.id = s.getColumn(0).getInt64();
  v.name = s.getColumn(1).getString();
  v.source_file = s.getColumn(2).getString();
  v.geometry_text = s.getColumn(3).getString();
  v.geometry_sha256 = s.getColumn(4).getString();
  v.frontal_area_m2 = s.getColumn(5).getDouble();
  v.length_m = s.getColumn(6).getDouble();
  v.created_utc = s.getColumn(7).getString();
  return v;
}

constexpr const char* kCalibrationColumns =
    "SELECT id, name, source_file, units, report_json, cases_json, checksum, calibrated_utc, "
    "created_utc, notes, session_run_id FROM calibrations ";

CalibrationRecord read_calibration(SQLite::Database& db, SQLite::Statement& s) {
  CalibrationRecord c;
  c.id = s.getColumn(0).getInt64();
  c.name = s.getColumn(1).getString();
  c.source_file = s.getColumn(2).getString();
  c.units = s.getColumn(3).getString();
  c.report_json = s.getColumn(4).getString();
  c.cases_json = s.getColumn(5).getString();
  c.checksum = s.getColumn(6).getString();
  c.calibrated_utc = s.getColumn(7).getString();
  c.created_utc = s.getColumn(8).getString();
  c.notes = s.getColumn(9).getString();
  c.session_run_id = get_optional_id(s.getColumn(10));
  SQLite::Statement m(db,
                      "SELECT row, col, value FROM calibration_matrix WHERE calibration_id = ?");
  m.bind(1, static_cast<std::int64_t>(c.id));
  while (m.executeStep())
    c.matrix(m.getColumn(0).getInt(), m.getColumn(1).getInt()) = m.getColumn(2).getDouble();
  return c;
}

constexpr const char* kRunColumns =
    "SELECT id, vehicle_id, calibration_id, operator_name, notes, started_utc, finished_utc, "
    "configuration_json, device, program_version, status, recorder, kind FROM runs ";

RunRecord read_run(SQLite::Database& db, SQLite::Statement& s) {
  RunRecord r;
  r.id = s.getColumn(0).getInt64();
  r.vehicle_id = get_optional_id(s.getColumn(1)).value_or(0);
  r.calibration_id = get_optional_id(s.getColumn(2));
  r.operator_name = s.getColumn(3).getString();
  r.notes = s.getColumn(4).getString();
  r.started_utc = s.getColumn(5).getString();
  r.finished_utc = s.getColumn(6).getString();
  r.configuration_json = s.getColumn(7).getString();
  r.device = s.getColumn(8).getString();
  r.program_version = s.getColumn(9).getString();
  r.status = run_status_from_string(s.getColumn(10).getString());
  r.recorder = s.getColumn(11).getString();
  r.kind = run_kind_from_string(s.getColumn(12).getString());
  r.fit_ids = ids(db, "SELECT fit_id FROM run_fits WHERE run_id = ? ORDER BY fit_id", r.id);
  return r;
}

// Column 15 is the raw blob, or NULL when the caller did not ask for it; column 16 the quality;
// column 17 the point's number among its run's points of its kind (counted here, so a filtered
// query still numbers the points as the whole run does); column 18 the zero it closes.
std::string point_select(bool with_raw) {
  return std::string(
             "SELECT id, run_id, sequence, kind, speed_mps, rpm, manometer_h_m, manometer_h0_m, "
             "height_m, pitch_rad, gap_over_d, acquired_utc, notes, channel_count, scan_count, ") +
         (with_raw ? "raw" : "NULL") +
         ", quality, (SELECT count(*) FROM points q WHERE q.run_id = points.run_id AND q.kind = "
         "points.kind AND q.sequence <= points.sequence), closes_zero_id FROM points ";
}

PointRecord read_point(SQLite::Database& db, SQLite::Statement& s) {
  PointRecord p;
  p.id = s.getColumn(0).getInt64();
  p.run_id = s.getColumn(1).getInt64();
  p.sequence = s.getColumn(2).getInt();
  p.kind = point_kind_from_string(s.getColumn(3).getString());
  p.speed_mps = s.getColumn(4).getDouble();
  p.rpm = s.getColumn(5).getDouble();
  p.manometer_h_m = s.getColumn(6).getDouble();
  p.manometer_h0_m = s.getColumn(7).getDouble();
  p.height_m = s.getColumn(8).getDouble();
  p.pitch_rad = s.getColumn(9).getDouble();
  p.gap_over_d = s.getColumn(10).getDouble();
  p.acquired_utc = s.getColumn(11).getString();
  p.notes = s.getColumn(12).getString();
  p.raw.channels = s.getColumn(13).getInt();
  p.raw.scans = s.getColumn(14).getInt();
  const SQLite::Column raw = s.getColumn(15);
  if (!raw.isNull())
    p.raw.counts = decode_counts(raw.getBlob(), static_cast<std::size_t>(raw.getBytes()));
  p.quality = point_quality_from_string(s.getColumn(16).getString());
  p.number = s.getColumn(17).getInt();
  p.closes_zero_id = get_optional_id(s.getColumn(18));
  SQLite::Statement c(db,
                      "SELECT mean_v, std_v, volts_per_count, volts_offset, clipped "
                      "FROM point_channels WHERE point_id = ? ORDER BY channel");
  c.bind(1, static_cast<std::int64_t>(p.id));
  bool clipped_known = true;
  while (c.executeStep()) {
    p.mean_v.push_back(c.getColumn(0).getDouble());
    p.std_v.push_back(c.getColumn(1).getDouble());
    p.raw.volts_per_count.push_back(c.getColumn(2).getDouble());
    p.raw.volts_offset.push_back(c.getColumn(3).getDouble());
    clipped_known = clipped_known && !c.getColumn(4).isNull();
    p.clipped.push_back(c.getColumn(4).isNull() ? 0 : c.getColumn(4).getInt());
  }
  if (!clipped_known) p.clipped.clear();  // stored before schema 6: unknown
  return p;
}

constexpr const char* kReductionColumns =
    "SELECT id, point_id, calibration_id, zero_point_id, fx, fy, fz, mx, my, mz, "
    "u_fx, u_fy, u_fz, u_mx, u_my, u_mz, speed_mps, density_kgm3, cs, u_cs, cx, u_cx, cy, u_cy, "
    "cz, u_cz, cm, u_cm, created_utc, program_version, is_current, notes FROM reductions ";

ReductionRecord read_reduction(SQLite::Database& db, SQLite::Statement& s) {
  ReductionRecord r;
  r.id = s.getColumn(0).getInt64();
  r.point_id = s.getColumn(1).getInt64();
  r.calibration_id = get_optional_id(s.getColumn(2));
  r.zero_point_id = get_optional_id(s.getColumn(3));
  for (int i = 0; i < 6; ++i) {
    r.loads(i) = get_real(s.getColumn(4 + i));
    r.u_loads(i) = get_real(s.getColumn(10 + i));
  }
  r.speed_mps = get_real(s.getColumn(16));
  r.density_kgm3 = get_real(s.getColumn(17));
  r.cs = get_real(s.getColumn(18));
  r.u_cs = get_real(s.getColumn(19));
  r.cx = get_real(s.getColumn(20));
  r.u_cx = get_real(s.getColumn(21));
  r.cy = get_real(s.getColumn(22));
  r.u_cy = get_real(s.getColumn(23));
  r.cz = get_real(s.getColumn(24));
  r.u_cz = get_real(s.getColumn(25));
  r.cm = get_real(s.getColumn(26));
  r.u_cm = get_real(s.getColumn(27));
  r.created_utc = s.getColumn(28).getString();
  r.program_version = s.getColumn(29).getString();
  r.is_current = s.getColumn(30).getInt() != 0;
  r.notes = s.getColumn(31).getString();
  r.fit_ids =
      ids(db, "SELECT fit_id FROM reduction_fits WHERE reduction_id = ? ORDER BY fit_id", r.id);
  // A notebook opened read-only may be older than schema 7: its reductions have no budget.
  if (db.tableExists("reduction_budget")) {
    SQLite::Statement b(db,
                        "SELECT source, description, u, unit, distribution, u_cs, u_cx, u_cy, "
                        "u_cz, u_cm FROM reduction_budget WHERE reduction_id = ? ORDER BY position");
    b.bind(1, static_cast<std::int64_t>(r.id));
    while (b.executeStep()) {
      BudgetLineRecord line;
      line.source = b.getColumn(0).getString();
      line.description = b.getColumn(1).getString();
      line.u = get_real(b.getColumn(2));
      line.unit = b.getColumn(3).getString();
      line.distribution = b.getColumn(4).getString();
      int column = 5;
      for (double BudgetLineRecord::*c : {&BudgetLineRecord::u_cs, &BudgetLineRecord::u_cx,
                                          &BudgetLineRecord::u_cy, &BudgetLineRecord::u_cz,
                                          &BudgetLineRecord::u_cm})
        line.*c = get_real(b.getColumn(column++));
      r.budget.push_back(std::move(line));
    }
  }
  return r;
}

constexpr const char* kPredictionColumns =
    "SELECT id, vehicle_sha256, panels_nt, panels_nx, gap_over_d, pitch_rad, cs, cm, cx, cy, cz, "
    "added_mass_json, solve_seconds, timing_json, program_version, created_utc, cs_error, "
    "cm_error, cx_error, cz_error, error_method FROM predictions ";

PredictionRecord read_prediction(SQLite::Statement& s) {
  PredictionRecord p;
  p.id = s.getColumn(0).getInt64();
  p.vehicle_sha256 = s.getColumn(1).getString();
  p.panels_nt = s.getColumn(2).getInt();
  p.panels_nx = s.getColumn(3).getInt();
  p.gap_over_d = s.getColumn(4).getDouble();
  p.pitch_rad = s.getColumn(5).getDouble();
  p.cs = get_real(s.getColumn(6));
  p.cm = get_real(s.getColumn(7));
  p.cx = get_real(s.getColumn(8));
  p.cy = get_real(s.getColumn(9));
  p.cz = get_real(s.getColumn(10));
  p.added_mass_json = s.getColumn(11).getString();
  p.solve_seconds = get_real(s.getColumn(12));
  p.timing_json = s.getColumn(13).getString();
  p.program_version = s.getColumn(14).getString();
  p.created_utc = s.getColumn(15).getString();
  p.cs_error = get_real(s.getColumn(16));
  p.cm_error = get_real(s.getColumn(17));
  p.cx_error = get_real(s.getColumn(18));
  p.cz_error = get_real(s.getColumn(19));
  p.error_method = s.getColumn(20).getString();
  return p;
}

}  // namespace

std::optional<VehicleRecord> vehicle(SQLite::Database& db, Id id) {
  SQLite::Statement s(db, std::string(kVehicleColumns) + "WHERE id = ?");
  s.bind(1, static_cast<std::int64_t>(id));
  if (!s.executeStep()) return std::nullopt;
  return read_vehicle(s);
}

std::optional<VehicleRecord> vehicle_by_hash(SQLite::Database& db, const std::string& sha256) {
  SQLite::Statement s(db, std::string(kVehicleColumns) + "WHERE geometry_sha256 = ?");
  s.bind(1, sha256);
  if (!s.executeStep()) return std::nullopt;
  return read_vehicle(s);
}

std::optional<CalibrationRecord> calibration(SQLite::Database& db, Id id) {
  SQLite::Statement s(db, std::string(kCalibrationColumns) + "WHERE id = ?");
  s.bind(1, static_cast<std::int64_t>(id));
  if (!s.executeStep()) return std::nullopt;
  return read_calibration(db, s);
}

std::vector<CalibrationRecord> calibrations(SQLite::Database& db) {
  SQLite::Statement s(db, std::string(kCalibrationColumns) + "ORDER BY id");
  std::vector<CalibrationRecord> out;
  while (s.executeStep()) out.push_back(read_calibration(db, s));
  return out;
}

std::optional<CorrectionFitRecord> fit(SQLite::Database& db, Id id) {
  SQLite::Statement s(db,
                      "SELECT id, kind, model, data_json, residual, created_utc, notes, "
                      "session_run_id FROM correction_fits WHERE id = ?");
  s.bind(1, static_cast<std::int64_t>(id));
  if (!s.executeStep()) return std::nullopt;
  CorrectionFitRecord f;
  f.id = s.getColumn(0).getInt64();
  f.kind = fit_kind_from_string(s.getColumn(1).getString());
  f.model = s.getColumn(2).getString();
  f.data_json = s.getColumn(3).getString();
  f.residual = get_real(s.getColumn(4));
  f.created_utc = s.getColumn(5).getString();
  f.notes = s.getColumn(6).getString();
  f.session_run_id = get_optional_id(s.getColumn(7));
  SQLite::Statement c(db, "SELECT value FROM fit_coefficients WHERE fit_id = ? ORDER BY idx");
  c.bind(1, static_cast<std::int64_t>(id));
  while (c.executeStep()) f.coefficients.push_back(c.getColumn(0).getDouble());
  return f;
}

std::optional<RunRecord> run(SQLite::Database& db, Id id) {
  SQLite::Statement s(db, std::string(kRunColumns) + "WHERE id = ?");
  s.bind(1, static_cast<std::int64_t>(id));
  if (!s.executeStep()) return std::nullopt;
  return read_run(db, s);
}

std::vector<RunRecord> runs(SQLite::Database& db) {
  SQLite::Statement s(db, std::string(kRunColumns) + "ORDER BY id");
  std::vector<RunRecord> out;
  while (s.executeStep()) out.push_back(read_run(db, s));
  return out;
}

std::vector<RunSummary> run_summaries(SQLite::Database& db) {
  std::vector<RunSummary> out;
  for (auto& r : runs(db)) {
    RunSummary s;
    SQLite::Statement names(
        db,
        "SELECT coalesce((SELECT name FROM vehicles WHERE id = ?3), ''), "
        "coalesce((SELECT name FROM calibrations WHERE id = ?2), ''), "
        "(SELECT count(*) FROM points p WHERE p.run_id = ?1 "
        " AND p.kind IN ('measurement', 'calibration_case', 'tare')), "
        "(SELECT count(*) FROM points p JOIN reductions d ON d.point_id = p.id "
        " AND d.is_current = 1 WHERE p.run_id = ?1 AND p.kind = 'measurement')");
    names.bind(1, static_cast<std::int64_t>(r.id));
    bind_optional_id(names, 2, r.calibration_id);
    names.bind(3, static_cast<std::int64_t>(r.vehicle_id));
    if (names.executeStep()) {
      s.vehicle_name = names.getColumn(0).getString();
      s.calibration_name = names.getColumn(1).getString();
      s.points = names.getColumn(2).getInt();
      s.reduced_points = names.getColumn(3).getInt();
    }
    s.run = std::move(r);
    out.push_back(std::move(s));
  }
  return out;
}

std::optional<PointRecord> point(SQLite::Database& db, Id id, bool with_raw) {
  SQLite::Statement s(db, point_select(with_raw) + "WHERE id = ?");
  s.bind(1, static_cast<std::int64_t>(id));
  if (!s.executeStep()) return std::nullopt;
  return read_point(db, s);
}

std::vector<PointRecord> points(SQLite::Database& db, Id run_id, bool with_raw,
                                int after_sequence) {
  SQLite::Statement s(
      db, point_select(with_raw) + "WHERE run_id = ? AND sequence > ? ORDER BY sequence");
  s.bind(1, static_cast<std::int64_t>(run_id));
  s.bind(2, after_sequence);
  std::vector<PointRecord> out;
  while (s.executeStep()) out.push_back(read_point(db, s));
  return out;
}

std::optional<ReductionRecord> current_reduction(SQLite::Database& db, Id point_id) {
  SQLite::Statement s(db, std::string(kReductionColumns) + "WHERE point_id = ? AND is_current = 1");
  s.bind(1, static_cast<std::int64_t>(point_id));
  if (!s.executeStep()) return std::nullopt;
  return read_reduction(db, s);
}

std::vector<ReductionRecord> reductions(SQLite::Database& db, Id point_id) {
  SQLite::Statement s(db, std::string(kReductionColumns) + "WHERE point_id = ? ORDER BY id");
  s.bind(1, static_cast<std::int64_t>(point_id));
  std::vector<ReductionRecord> out;
  while (s.executeStep()) out.push_back(read_reduction(db, s));
  return out;
}

std::vector<PointWithReduction> reduced_points(SQLite::Database& db, Id run_id,
                                               int after_sequence) {
  std::vector<PointWithReduction> out;
  for (auto& p : points(db, run_id, false, after_sequence)) {
    auto reduction = current_reduction(db, p.id);
    out.push_back({std::move(p), std::move(reduction)});
  }
  return out;
}

std::optional<PredictionRecord> find_prediction(SQLite::Database& db, const PredictionKey& key) {
  SQLite::Statement s(db, std::string(kPredictionColumns) +
                              "WHERE vehicle_sha256 = ? AND panels_nt = ? AND panels_nx = ? "
                              "AND abs(gap_over_d - ?) <= ? AND abs(pitch_rad - ?) <= ? "
                              "AND (? = '' OR program_version = ?) ORDER BY id DESC LIMIT 1");
  s.bind(1, key.vehicle_sha256);
  s.bind(2, key.panels_nt);
  s.bind(3, key.panels_nx);
  s.bind(4, key.gap_over_d);
  s.bind(5, kPredictionKeyTolerance);
  s.bind(6, key.pitch_rad);
  s.bind(7, kPredictionKeyTolerance);
  s.bind(8, key.program_version);
  s.bind(9, key.program_version);
  if (!s.executeStep()) return std::nullopt;
  return read_prediction(s);
}

std::vector<PredictionRecord> predictions(SQLite::Database& db, const std::string& vehicle_sha256,
                                          int panels_nt, int panels_nx) {
  SQLite::Statement s(db, std::string(kPredictionColumns) +
                              "WHERE vehicle_sha256 = ? AND panels_nt = ? AND panels_nx = ? "
                              "ORDER BY pitch_rad, gap_over_d, id DESC");
  s.bind(1, vehicle_sha256);
  s.bind(2, panels_nt);
  s.bind(3, panels_nx);
  std::vector<PredictionRecord> out;
  while (s.executeStep()) {
    auto p = read_prediction(s);
    // Rows of one configuration (within the key tolerance) are adjacent, newest first.
    if (!out.empty() && std::abs(out.back().gap_over_d - p.gap_over_d) <= kPredictionKeyTolerance &&
        std::abs(out.back().pitch_rad - p.pitch_rad) <= kPredictionKeyTolerance)
      continue;
    out.push_back(std::move(p));
  }
  return out;
}

}  // namespace tl::db::queries
