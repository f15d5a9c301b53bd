// The recorder's store: runs, their points with the raw scans, and the points' reductions, as
// recorded and as reprocessed.
#include <SQLiteCpp/Statement.h>

#include <algorithm>
#include <map>
#include <utility>
#include <vector>

#include "common/error.hpp"
#include "db/queries.hpp"
#include "db/raw_blob.hpp"
#include "db/recorder.hpp"
#include "db/sql_values.hpp"
#include "db/store.hpp"
#include "db/transaction.hpp"
#include "db/utc_time.hpp"

namespace tl::db {
namespace {

using SQLite::Statement;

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
  if (!r.budget.empty()) {
    Statement b(sql,
                "INSERT INTO reduction_budget (reduction_id, position, source, description, u, "
                "unit, distribution, u_cs, u_cx, u_cy, u_cz, u_cm) "
                "VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)");
    int position = 1;
    for (const BudgetLineRecord& line : r.budget) {
      int c = 1;
      b.bind(c++, i64(id));
      b.bind(c++, position++);
      b.bind(c++, line.source);
      b.bind(c++, line.description);
      bind_real(b, c++, line.u);
      b.bind(c++, line.unit);
      b.bind(c++, line.distribution);
      for (double v : {line.u_cs, line.u_cx, line.u_cy, line.u_cz, line.u_cm}) bind_real(b, c++, v);
      b.exec();
      b.reset();
    }
  }
  return id;
}

// What makes a point reprocessable: the raw scans and the per-channel conversion must agree.
void validate_point(const PointRecord& p) {
  const std::string who =
      "the point of sequence number " + std::to_string(p.sequence) + " in run " +
      std::to_string(p.run_id);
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
  if (!p.clipped.empty() && p.clipped.size() != n)
    throw tl::StorageError(who + ": clipped samples need one count per channel (" +
                           std::to_string(n) + ")");
  const bool any_clipped = std::any_of(p.clipped.begin(), p.clipped.end(), [](int c) { return c > 0; });
  if (any_clipped && p.quality != PointQuality::Clipped)
    throw tl::StorageError(who + ": has clipped samples but is not marked clipped");
}

// Runs left open by a recorder of this machine that has ended (kill -9, a lost terminal) are
// closed as aborted by the next run, saying so; their points stay as they are.
void close_runs_of_gone_recorders(SQLite::Database& sql) {
  Statement open(sql, "SELECT id, recorder FROM runs WHERE status = 'open' AND recorder != ''");
  std::vector<std::pair<Id, std::string>> gone;
  while (open.executeStep())
    if (recorder_state(open.getColumn(1).getString()) == RecorderState::Gone)
      gone.emplace_back(open.getColumn(0).getInt64(), open.getColumn(1).getString());
  if (gone.empty()) return;
  Statement close(sql,
                  "UPDATE runs SET status = 'aborted', finished_utc = ?, "
                  "notes = CASE WHEN notes = '' THEN ? ELSE notes || char(10) || ? END "
                  "WHERE id = ?");
  for (const auto& [id, recorder] : gone) {
    close.reset();
    const std::string why = "stopped: its recorder (" + recorder +
                            ") ended without closing the run; closed by the next run";
    close.bind(1, utc_now_iso8601());
    close.bind(2, why);
    close.bind(3, why);
    close.bind(4, i64(id));
    close.exec();
  }
}

}  // namespace

Id Store::begin_run(RunRecord r) {
  return in_write(db_, "starting a run", [&](SQLite::Database& sql) -> Id {
    close_runs_of_gone_recorders(sql);
    Statement s(sql,
                "INSERT INTO runs (vehicle_id, calibration_id, operator_name, notes, started_utc, "
                "finished_utc, configuration_json, device, program_version, status, recorder, "
                "kind) VALUES (?, ?, ?, ?, ?, '', ?, ?, ?, 'open', ?, ?)");
    bind_optional_id(s, 1, r.vehicle_id ? std::optional<Id>(r.vehicle_id) : std::nullopt);
    bind_optional_id(s, 2, r.calibration_id);
    s.bind(3, r.operator_name);
    s.bind(4, r.notes);
    s.bind(5, or_now(r.started_utc));
    s.bind(6, r.configuration_json.empty() ? "{}" : r.configuration_json);
    s.bind(7, r.device);
    s.bind(8, or_version(r.program_version));
    s.bind(9, r.recorder.empty() ? this_recorder() : r.recorder);
    s.bind(10, std::string(to_string(r.kind)));
    s.exec();
    const Id id = sql.getLastInsertRowid();
    insert_fit_links(sql, "INSERT INTO run_fits (run_id, fit_id) VALUES (?, ?)", id, r.fit_ids);
    return id;
  });
}

bool Store::resume_run(Id run_id) {
  return in_write(db_, "resuming run " + std::to_string(run_id), [&](SQLite::Database& sql) {
    Statement q(sql, "SELECT status, recorder FROM runs WHERE id = ?");
    q.bind(1, i64(run_id));
    if (!q.executeStep()) return false;
    const RunStatus status = run_status_from_string(q.getColumn(0).getString());
    if (status == RunStatus::Complete) return false;
    if (status == RunStatus::Open &&
        recorder_state(q.getColumn(1).getString()) != RecorderState::Gone)
      return false;
    Statement u(sql,
                "UPDATE runs SET status = 'open', finished_utc = '', recorder = ?, "
                "notes = CASE WHEN notes = '' THEN ? ELSE notes || char(10) || ? END WHERE id = ?");
    const std::string why = "resumed " + utc_now_iso8601() + " by " + this_recorder();
    u.bind(1, this_recorder());
    u.bind(2, why);
    u.bind(3, why);
    u.bind(4, i64(run_id));
    return u.exec() == 1;
  });
}

void Store::finish_run(Id run_id, RunStatus status, const std::string& notes_to_append) {
  const std::string doing = "finishing run " + std::to_string(run_id);
  if (status == RunStatus::Open)
    throw tl::StorageError(db_.path().string() + ": " + doing +
                           ": a run finishes as complete or aborted");
  in_write(db_, doing, [&](SQLite::Database& sql) {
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
  return in_snapshot(db_, "reading run " + std::to_string(id),
                     [&](SQLite::Database& sql) { return queries::run(sql, id); });
}

std::vector<Id> Store::ids(RecordKind kind) {
  return in_snapshot(db_, "reading the ids",
                     [&](SQLite::Database& sql) { return record_ids(sql, kind); });
}

std::vector<RunRecord> Store::runs() {
  return in_snapshot(db_, "reading the runs",
                     [&](SQLite::Database& sql) { return queries::runs(sql); });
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
  return in_write(db_, doing, [&](SQLite::Database& sql) -> Id {
    Statement s(sql,
                "INSERT INTO points (run_id, sequence, kind, speed_mps, rpm, manometer_h_m, "
                "manometer_h0_m, height_m, pitch_rad, gap_over_d, acquired_utc, notes, "
                "channel_count, scan_count, raw, quality, closes_zero_id) "
                "VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)");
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
    s.bind(16, std::string(to_string(p.quality)));
    bind_optional_id(s, 17, p.closes_zero_id);
    s.exec();
    const Id id = sql.getLastInsertRowid();
    Statement c(sql,
                "INSERT INTO point_channels (point_id, channel, mean_v, std_v, volts_per_count, "
                "volts_offset, clipped) VALUES (?, ?, ?, ?, ?, ?, ?)");
    for (int ch = 0; ch < p.raw.channels; ++ch) {
      const auto i = static_cast<std::size_t>(ch);
      c.bind(1, i64(id));
      c.bind(2, ch);
      bind_real(c, 3, p.mean_v[i]);
      bind_real(c, 4, p.std_v[i]);
      bind_real(c, 5, p.raw.volts_per_count[i]);
      bind_real(c, 6, p.raw.volts_offset[i]);
      if (p.clipped.empty())
        c.bind(7);
      else
        c.bind(7, p.clipped[i]);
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
  return in_snapshot(db_, "reading the points of run " + std::to_string(run_id),
                     [&](SQLite::Database& sql) { return queries::points(sql, run_id, with_raw); });
}

std::optional<PointRecord> Store::point(Id point_id, bool with_raw) {
  return in_snapshot(db_, "reading point " + std::to_string(point_id), [&](SQLite::Database& sql) {
    return queries::point(sql, point_id, with_raw);
  });
}

std::vector<Id> Store::add_reductions(std::span<const ReductionRecord> reductions,
                                      bool make_current) {
  return in_write(db_, "storing " + std::to_string(reductions.size()) + " reductions",
                  [&](SQLite::Database& sql) {
                    std::vector<Id> ids;
                    ids.reserve(reductions.size());
                    for (const auto& r : reductions)
                      ids.push_back(insert_reduction(sql, r, make_current));
                    return ids;
                  });
}

ReprocessPlan Store::reprocess_plan(Id run_id, Id calibration_id, std::vector<Id> fit_ids) {
  return in_snapshot(
      db_, "reading run " + std::to_string(run_id) + " for reprocessing",
      [&](SQLite::Database& sql) {
        ReprocessPlan plan;
        auto run = queries::run(sql, run_id);
        if (!run)
          throw no_such(RecordKind::Run, run_id, db_.path(), record_ids(sql, RecordKind::Run),
                        "--run");
        plan.run = std::move(*run);
        if (plan.run.kind != RunKind::Measurement)
          throw tl::InputError("", 0, "--run",
                               "run " + std::to_string(run_id) + " is a " +
                                   std::string(to_string(plan.run.kind)) +
                                   " session, not a measurement run: it has nothing to reprocess");
        auto vehicle = queries::vehicle(sql, plan.run.vehicle_id);
        if (!vehicle) throw tl::StorageError("the run's vehicle is missing");
        plan.vehicle = std::move(*vehicle);
        auto calibration = queries::calibration(sql, calibration_id);
        if (!calibration)
          throw no_such(RecordKind::Calibration, calibration_id, db_.path(),
                        record_ids(sql, RecordKind::Calibration), "--calibration");
        plan.calibration = std::move(*calibration);
        for (Id fit_id : fit_ids.empty() ? plan.run.fit_ids : fit_ids) {
          auto fit = queries::fit(sql, fit_id);
          if (!fit)
            throw no_such(RecordKind::CorrectionFit, fit_id, db_.path(),
                          record_ids(sql, RecordKind::CorrectionFit), "--fit");
          plan.fits.push_back(std::move(*fit));
        }
        std::vector<PointRecord> all = queries::points(sql, run_id, true);
        // The zero reading that closes each opening zero (the last, should there be several).
        std::map<Id, const PointRecord*> closing;
        for (const auto& p : all)
          if (p.closes_zero_id) closing[*p.closes_zero_id] = &p;
        std::optional<PointRecord> last_zero;
        for (auto& p : all) {
          if (p.kind == PointKind::Zero && !p.closes_zero_id) {
            last_zero = p;
          } else if (p.kind == PointKind::Measurement) {
            auto current = queries::current_reduction(sql, p.id);
            std::optional<PointRecord> closed;
            if (last_zero)
              if (auto c = closing.find(last_zero->id); c != closing.end()) closed = *c->second;
            plan.points.push_back({std::move(p), last_zero, std::move(current), std::move(closed)});
          }
        }
        return plan;
      });
}

std::optional<ReductionRecord> Store::current_reduction(Id point_id) {
  return in_snapshot(
      db_, "reading the reduction of point " + std::to_string(point_id),
      [&](SQLite::Database& sql) { return queries::current_reduction(sql, point_id); });
}

std::vector<ReductionRecord> Store::reductions(Id point_id) {
  return in_snapshot(db_, "reading the reductions of point " + std::to_string(point_id),
                     [&](SQLite::Database& sql) { return queries::reductions(sql, point_id); });
}

std::vector<PointWithReduction> Store::reduced_points(Id run_id) {
  return in_snapshot(db_, "reading the points of run " + std::to_string(run_id),
                     [&](SQLite::Database& sql) { return queries::reduced_points(sql, run_id); });
}

}  // namespace tl::db
