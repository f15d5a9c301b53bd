#include "db/store.hpp"

#include <SQLiteCpp/Statement.h>
#include <SQLiteCpp/Transaction.h>

#include <cmath>

#include "common/error.hpp"
#include "common/version.hpp"
#include "db/hashes.hpp"
#include "db/queries.hpp"
#include "db/raw_blob.hpp"
#include "db/schema.hpp"
#include "db/sql_values.hpp"
#include "db/utc_time.hpp"

namespace tl::db {
namespace {

using SQLite::Statement;
using SQLite::Transaction;
using SQLite::TransactionBehavior;

std::int64_t i64(Id id) { return static_cast<std::int64_t>(id); }

std::string or_now(const std::string& text) { return text.empty() ? utc_now_iso8601() : text; }
std::string or_version(const std::string& text) { return text.empty() ? tl::kVersion : text; }

// Runs a write in one IMMEDIATE transaction: the write lock is taken at BEGIN, so a second
// writer waits (busy_timeout) there instead of failing half-way with SQLITE_BUSY.
template <typename F>
auto write(Database& db, const std::string& doing, F&& body) {
  try {
    Transaction transaction(db.sql(), TransactionBehavior::IMMEDIATE);
    auto result = body(db.sql());
    transaction.commit();
    return result;
  } catch (const std::exception& e) {
    throw_storage_error(db.path(), doing, e);
  }
}

template <typename F>
auto read(Database& db, const std::string& doing, F&& body) {
  try {
    // One read transaction: everything the body reads belongs to the same instant.
    Transaction transaction(db.sql(), TransactionBehavior::DEFERRED);
    auto result = body(db.sql());
    transaction.commit();
    return result;
  } catch (const std::exception& e) {
    throw_storage_error(db.path(), doing, e);
  }
}

void insert_fit_links(SQLite::Database& sql, const char* insert, Id owner,
                      const std::vector<Id>& fits) {
  Statement s(sql, insert);
  for (Id fit : fits) {
    s.bind(1, i64(owner));
    s.bind(2, i64(fit));
    s.exec();
    s.reset();
  }
}

Id insert_reduction(SQLite::Database& sql, const ReductionRecord& r, bool make_current) {
  if (make_current) {
    Statement old(sql,
                  "UPDATE reductions SET is_current = 0 WHERE point_id = ? AND is_current = 1");
    old.bind(1, i64(r.point_id));
    old.exec();
  }
  Statement s(sql,
              "INSERT INTO reductions (point_id, calibration_id, zero_point_id, fx, fy, fz, mx, "
              "my, mz, u_fx, u_fy, u_fz, u_mx, u_my, u_mz, speed_mps, density_kgm3, cs, u_cs, "
              "cx, u_cx, cy, u_cy, cz, u_cz, cm, u_cm, created_utc, program_version, is_current, "
              "notes) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, "
              "?, ?, ?, ?, ?, ?, ?, ?, ?)");
  int k = 1;
  s.bind(k++, i64(r.point_id));
  bind_optional_id(s, k++, r.calibration_id);
  bind_optional_id(s, k++, r.zero_point_id);
  for (int i = 0; i < 6; ++i) bind_real(s, k++, r.loads(i));
  for (int i = 0; i < 6; ++i) bind_real(s, k++, r.u_loads(i));
  for (double v : {r.speed_mps, r.density_kgm3, r.cs, r.u_cs, r.cx, r.u_cx, r.cy, r.u_cy, r.cz,
                   r.u_cz, r.cm, r.u_cm})
    bind_real(s, k++, v);
  s.bind(k++, or_now(r.created_utc));
  s.bind(k++, or_version(r.program_version));
  s.bind(k++, make_current ? 1 : 0);
  s.bind(k++, r.notes);
  s.exec();
  const Id id = sql.getLastInsertRowid();
  insert_fit_links(sql, "INSERT INTO reduction_fits (reduction_id, fit_id) VALUES (?, ?)", id,
                   r.fit_ids);
  return id;
}

// What makes a point reprocessable: the raw scans and the per-channel conversion must agree.
void validate_point(const PointRecord& p) {
  const std::string who =
      "point " + std::to_string(p.sequence) + " of run " + std::to_string(p.run_id);
  const auto& r = p.raw;
  if (p.sequence < 1) throw tl::StorageError(who + ": sequence numbers start at 1");
  if (r.channels < 1 || r.scans < 1)
    throw tl::StorageError(who + ": raw scans need at least one channel and one scan (got " +
                           std::to_string(r.channels) + " channels, " + std::to_string(r.scans) +
                           " scans)");
  const auto expected = static_cast<std::size_t>(r.channels) * static_cast<std::size_t>(r.scans);
  if (r.counts.size() != expected)
    throw tl::StorageError(who + ": raw scans hold " + std::to_string(r.counts.size()) +
                           " counts, expected channels x scans = " + std::to_string(expected));
  const auto n = static_cast<std::size_t>(r.channels);
  if (p.mean_v.size() != n || p.std_v.size() != n || r.volts_per_count.size() != n ||
      r.volts_offset.size() != n)
    throw tl::StorageError(who +
                           ": mean, std, volts_per_count and volts_offset need one value "
                           "per channel (" +
                           std::to_string(n) + ")");
}

}  // namespace

Store::Store(Database db) : db_(std::move(db)) {
  if (db_.read_only())
    throw tl::StorageError(db_.path().string() + ": a Store needs a writable database");
}

Store::Store(const std::filesystem::path& path, OpenOptions options)
    : Store(Database(path, options)) {}

Id Store::add_vehicle(VehicleRecord v) {
  v.geometry_sha256 = sha256_hex(v.geometry_text);
  return write(db_, "storing vehicle '" + v.name + "'", [&](SQLite::Database& sql) -> Id {
    Statement existing(sql, "SELECT id FROM vehicles WHERE geometry_sha256 = ?");
    existing.bind(1, v.geometry_sha256);
    if (existing.executeStep()) return existing.getColumn(0).getInt64();
    Statement s(sql,
                "INSERT INTO vehicles (name, source_file, geometry_text, geometry_sha256, "
                "frontal_area_m2, length_m, created_utc) VALUES (?, ?, ?, ?, ?, ?, ?)");
    s.bind(1, v.name);
    s.bind(2, v.source_file);
    s.bind(3, v.geometry_text);
    s.bind(4, v.geometry_sha256);
    bind_real(s, 5, v.frontal_area_m2);
    bind_real(s, 6, v.length_m);
    s.bind(7, or_now(v.created_utc));
    s.exec();
    return sql.getLastInsertRowid();
  });
}

std::optional<VehicleRecord> Store::vehicle(Id id) {
  return read(db_, "reading vehicle " + std::to_string(id),
              [&](SQLite::Database& sql) { return queries::vehicle(sql, id); });
}

std::optional<VehicleRecord> Store::vehicle_by_hash(const std::string& sha256) {
  return read(db_, "reading vehicle " + sha256,
              [&](SQLite::Database& sql) { return queries::vehicle_by_hash(sql, sha256); });
}

Id Store::add_calibration(CalibrationRecord c) {
  const std::string doing = "storing calibration '" + c.name + "'";
  if (!c.matrix.allFinite())
    throw tl::StorageError(db_.path().string() + ": " + doing + ": the matrix is not finite");
  const std::string checksum = calibration_checksum(c.matrix, c.cases_json);
  if (!c.checksum.empty() && c.checksum != checksum)
    throw tl::StorageError(db_.path().string() + ": " + doing +
                           ": the given checksum does not match the matrix and cases");
  c.checksum = checksum;
  return write(db_, doing, [&](SQLite::Database& sql) -> Id {
    Statement s(sql,
                "INSERT INTO calibrations (name, source_file, units, report_json, cases_json, "
                "checksum, calibrated_utc, created_utc, notes) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?)");
    s.bind(1, c.name);
    s.bind(2, c.source_file);
    s.bind(3, c.units);
    s.bind(4, c.report_json.empty() ? "{}" : c.report_json);
    s.bind(5, c.cases_json);
    s.bind(6, c.checksum);
    const std::string now = utc_now_iso8601();
    s.bind(7, c.calibrated_utc.empty() ? now : c.calibrated_utc);
    s.bind(8, c.created_utc.empty() ? now : c.created_utc);
    s.bind(9, c.notes);
    s.exec();
    const Id id = sql.getLastInsertRowid();
    Statement m(sql,
                "INSERT INTO calibration_matrix (calibration_id, row, col, value) "
                "VALUES (?, ?, ?, ?)");
    for (int r = 0; r < 6; ++r)
      for (int col = 0; col < 6; ++col) {
        m.bind(1, i64(id));
        m.bind(2, r);
        m.bind(3, col);
        m.bind(4, c.matrix(r, col));
        m.exec();
        m.reset();
      }
    return id;
  });
}

std::optional<CalibrationRecord> Store::calibration(Id id) {
  return read(db_, "reading calibration " + std::to_string(id),
              [&](SQLite::Database& sql) { return queries::calibration(sql, id); });
}

std::vector<CalibrationRecord> Store::calibrations() {
  return read(db_, "reading the calibrations",
              [&](SQLite::Database& sql) { return queries::calibrations(sql); });
}

Id Store::add_fit(CorrectionFitRecord f) {
  return write(db_, "storing a " + std::string(to_string(f.kind)) + " fit",
               [&](SQLite::Database& sql) -> Id {
                 Statement s(sql,
                             "INSERT INTO correction_fits (kind, model, data_json, residual, "
                             "created_utc, notes) VALUES (?, ?, ?, ?, ?, ?)");
                 s.bind(1, std::string(to_string(f.kind)));
                 s.bind(2, f.model);
                 s.bind(3, f.data_json.empty() ? "[]" : f.data_json);
                 bind_real(s, 4, f.residual);
                 s.bind(5, or_now(f.created_utc));
                 s.bind(6, f.notes);
                 s.exec();
                 const Id id = sql.getLastInsertRowid();
                 Statement c(sql,
                             "INSERT INTO fit_coefficients (fit_id, idx, value) VALUES (?, ?, ?)");
                 for (std::size_t i = 0; i < f.coefficients.size(); ++i) {
                   c.bind(1, i64(id));
                   c.bind(2, static_cast<std::int64_t>(i));
                   bind_real(c, 3, f.coefficients[i]);
                   c.exec();
                   c.reset();
                 }
                 return id;
               });
}

std::optional<CorrectionFitRecord> Store::fit(Id id) {
  return read(db_, "reading correction fit " + std::to_string(id),
              [&](SQLite::Database& sql) { return queries::fit(sql, id); });
}

std::optional<CorrectionFitRecord> Store::latest_fit(FitKind kind) {
  const auto id = read(db_, "finding the latest " + std::string(to_string(kind)) + " fit",
                       [&](SQLite::Database& sql) -> std::optional<Id> {
                         Statement s(sql, "SELECT max(id) FROM correction_fits WHERE kind = ?");
                         s.bind(1, std::string(to_string(kind)));
                         if (!s.executeStep() || s.getColumn(0).isNull()) return std::nullopt;
                         return s.getColumn(0).getInt64();
                       });
  if (!id) return std::nullopt;
  return fit(*id);
}

Id Store::begin_run(RunRecord r) {
  return write(db_, "starting a run", [&](SQLite::Database& sql) -> Id {
    Statement s(sql,
                "INSERT INTO runs (vehicle_id, calibration_id, operator_name, notes, started_utc, "
                "finished_utc, configuration_json, device, program_version, status) "
                "VALUES (?, ?, ?, ?, ?, '', ?, ?, ?, 'open')");
    s.bind(1, i64(r.vehicle_id));
    bind_optional_id(s, 2, r.calibration_id);
    s.bind(3, r.operator_name);
    s.bind(4, r.notes);
    s.bind(5, or_now(r.started_utc));
    s.bind(6, r.configuration_json.empty() ? "{}" : r.configuration_json);
    s.bind(7, r.device);
    s.bind(8, or_version(r.program_version));
    s.exec();
    const Id id = sql.getLastInsertRowid();
    insert_fit_links(sql, "INSERT INTO run_fits (run_id, fit_id) VALUES (?, ?)", id, r.fit_ids);
    return id;
  });
}

void Store::finish_run(Id run_id, RunStatus status, const std::string& notes_to_append) {
  const std::string doing = "finishing run " + std::to_string(run_id);
  if (status == RunStatus::Open)
    throw tl::StorageError(db_.path().string() + ": " + doing +
                           ": a run finishes as complete or aborted");
  write(db_, doing, [&](SQLite::Database& sql) {
    Statement s(sql,
                "UPDATE runs SET status = ?, finished_utc = ?, "
                "notes = CASE WHEN ? = '' THEN notes WHEN notes = '' THEN ? "
                "ELSE notes || char(10) || ? END WHERE id = ?");
    s.bind(1, std::string(to_string(status)));
    s.bind(2, utc_now_iso8601());
    for (int k = 3; k <= 5; ++k) s.bind(k, notes_to_append);
    s.bind(6, i64(run_id));
    if (s.exec() != 1) throw tl::StorageError("there is no run " + std::to_string(run_id));
    return 0;
  });
}

std::optional<RunRecord> Store::run(Id id) {
  return read(db_, "reading run " + std::to_string(id),
              [&](SQLite::Database& sql) { return queries::run(sql, id); });
}

std::vector<RunRecord> Store::runs() {
  return read(db_, "reading the runs", [&](SQLite::Database& sql) { return queries::runs(sql); });
}

Id Store::add_point(PointRecord p, std::optional<ReductionRecord> reduction) {
  const std::string doing =
      "storing point " + std::to_string(p.sequence) + " of run " + std::to_string(p.run_id);
  try {
    validate_point(p);
  } catch (const std::exception& e) {
    throw_storage_error(db_.path(), doing, e);
  }
  const std::string blob = encode_counts(p.raw.counts);
  return write(db_, doing, [&](SQLite::Database& sql) -> Id {
    Statement s(sql,
                "INSERT INTO points (run_id, sequence, kind, speed_mps, rpm, manometer_h_m, "
                "manometer_h0_m, height_m, pitch_rad, gap_over_d, acquired_utc, notes, "
                "channel_count, scan_count, raw) "
                "VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)");
    s.bind(1, i64(p.run_id));
    s.bind(2, p.sequence);
    s.bind(3, std::string(to_string(p.kind)));
    int k = 4;
    for (double v : {p.speed_mps, p.rpm, p.manometer_h_m, p.manometer_h0_m, p.height_m, p.pitch_rad,
                     p.gap_over_d})
      bind_real(s, k++, v);
    s.bind(11, or_now(p.acquired_utc));
    s.bind(12, p.notes);
    s.bind(13, p.raw.channels);
    s.bind(14, p.raw.scans);
    s.bindNoCopy(15, blob.data(), static_cast<int>(blob.size()));
    s.exec();
    const Id id = sql.getLastInsertRowid();
    Statement c(sql,
                "INSERT INTO point_channels (point_id, channel, mean_v, std_v, volts_per_count, "
                "volts_offset) VALUES (?, ?, ?, ?, ?, ?)");
    for (int ch = 0; ch < p.raw.channels; ++ch) {
      const auto i = static_cast<std::size_t>(ch);
      c.bind(1, i64(id));
      c.bind(2, ch);
      bind_real(c, 3, p.mean_v[i]);
      bind_real(c, 4, p.std_v[i]);
      bind_real(c, 5, p.raw.volts_per_count[i]);
      bind_real(c, 6, p.raw.volts_offset[i]);
      c.exec();
      c.reset();
    }
    if (reduction) {
      reduction->point_id = id;
      insert_reduction(sql, *reduction, true);
    }
    return id;
  });
}

std::vector<PointRecord> Store::points(Id run_id, bool with_raw) {
  return read(db_, "reading the points of run " + std::to_string(run_id),
              [&](SQLite::Database& sql) { return queries::points(sql, run_id, with_raw); });
}

std::optional<PointRecord> Store::point(Id point_id, bool with_raw) {
  return read(db_, "reading point " + std::to_string(point_id),
              [&](SQLite::Database& sql) { return queries::point(sql, point_id, with_raw); });
}

std::vector<Id> Store::add_reductions(std::span<const ReductionRecord> reductions,
                                      bool make_current) {
  return write(db_, "storing " + std::to_string(reductions.size()) + " reductions",
               [&](SQLite::Database& sql) {
                 std::vector<Id> ids;
                 ids.reserve(reductions.size());
                 for (const auto& r : reductions)
                   ids.push_back(insert_reduction(sql, r, make_current));
                 return ids;
               });
}

ReprocessPlan Store::reprocess_plan(Id run_id, Id calibration_id, std::vector<Id> fit_ids) {
  return read(
      db_, "reading run " + std::to_string(run_id) + " for reprocessing",
      [&](SQLite::Database& sql) {
        ReprocessPlan plan;
        auto run = queries::run(sql, run_id);
        if (!run) throw tl::StorageError("there is no run " + std::to_string(run_id));
        plan.run = std::move(*run);
        auto vehicle = queries::vehicle(sql, plan.run.vehicle_id);
        if (!vehicle) throw tl::StorageError("the run's vehicle is missing");
        plan.vehicle = std::move(*vehicle);
        auto calibration = queries::calibration(sql, calibration_id);
        if (!calibration)
          throw tl::StorageError("there is no calibration " + std::to_string(calibration_id));
        plan.calibration = std::move(*calibration);
        for (Id fit_id : fit_ids.empty() ? plan.run.fit_ids : fit_ids) {
          auto fit = queries::fit(sql, fit_id);
          if (!fit) throw tl::StorageError("there is no correction fit " + std::to_string(fit_id));
          plan.fits.push_back(std::move(*fit));
        }
        std::optional<PointRecord> last_zero;
        for (auto& p : queries::points(sql, run_id, true)) {
          if (p.kind == PointKind::Zero) {
            last_zero = std::move(p);
          } else if (p.kind == PointKind::Measurement) {
            auto current = queries::current_reduction(sql, p.id);
            plan.points.push_back({std::move(p), last_zero, std::move(current)});
          }
        }
        return plan;
      });
}

std::optional<ReductionRecord> Store::current_reduction(Id point_id) {
  return read(db_, "reading the reduction of point " + std::to_string(point_id),
              [&](SQLite::Database& sql) { return queries::current_reduction(sql, point_id); });
}

std::vector<ReductionRecord> Store::reductions(Id point_id) {
  return read(db_, "reading the reductions of point " + std::to_string(point_id),
              [&](SQLite::Database& sql) { return queries::reductions(sql, point_id); });
}

std::vector<PointWithReduction> Store::reduced_points(Id run_id) {
  return read(db_, "reading the points of run " + std::to_string(run_id),
              [&](SQLite::Database& sql) { return queries::reduced_points(sql, run_id); });
}

Id Store::add_prediction(PredictionRecord p) {
  p.program_version = or_version(p.program_version);
  return write(db_, "storing a prediction", [&](SQLite::Database& sql) -> Id {
    const PredictionKey key{p.vehicle_sha256, p.panels_nt, p.panels_nx,
                            p.gap_over_d,     p.pitch_rad, p.program_version};
    if (auto existing = queries::find_prediction(sql, key)) return existing->id;
    Statement s(
        sql,
        "INSERT INTO predictions (vehicle_sha256, panels_nt, panels_nx, gap_over_d, "
        "pitch_rad, cs, cm, cx, cy, cz, added_mass_json, solve_seconds, timing_json, "
        "program_version, created_utc) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)");
    s.bind(1, p.vehicle_sha256);
    s.bind(2, p.panels_nt);
    s.bind(3, p.panels_nx);
    int k = 4;
    for (double v : {p.gap_over_d, p.pitch_rad, p.cs, p.cm, p.cx, p.cy, p.cz}) bind_real(s, k++, v);
    s.bind(11, p.added_mass_json.empty() ? "{}" : p.added_mass_json);
    bind_real(s, 12, p.solve_seconds);
    s.bind(13, p.timing_json.empty() ? "{}" : p.timing_json);
    s.bind(14, p.program_version);
    s.bind(15, or_now(p.created_utc));
    s.exec();
    return sql.getLastInsertRowid();
  });
}

std::optional<PredictionRecord> Store::find_prediction(const PredictionKey& key) {
  return read(db_, "looking up a prediction",
              [&](SQLite::Database& sql) { return queries::find_prediction(sql, key); });
}

}  // namespace tl::db
