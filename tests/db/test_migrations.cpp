// Migrations: databases written by every earlier schema version open with all their data intact.
#include <SQLiteCpp/Database.h>
#include <SQLiteCpp/Statement.h>
#include <SQLiteCpp/Transaction.h>
#include <gmock/gmock.h>
#include <cmath>
#include <gtest/gtest.h>

#include "common/error.hpp"
#include "db/migrations.hpp"
#include "db/raw_blob.hpp"
#include "db/schema.hpp"
#include "db/store.hpp"
#include "tests/db/db_fixtures.hpp"

namespace tl::db {
namespace {

using ::testing::HasSubstr;
using testing::TempDir;

// Fills a database of schema version 1 the way version 1 stored things: the reduction inline
// in the points table. Uses only SQL, as an old program would have.
struct V1Data {
  PointRecord zero, measured;
  ReductionRecord reduction;  // of `measured`, as v1 held it (no u_cy, u_cz, density, zero)
};

V1Data fill_v1(SQLite::Database& db) {
  SQLite::Transaction transaction(db);  // one commit, not one fsync per row
  db.exec(R"sql(
    INSERT INTO vehicles VALUES (1, 'csdl', 'csdl.toml', 'geometry', printf('%064d', 0), 0.0028, 0.2,
                                 '2025-01-01T00:00:00.000Z');
    INSERT INTO calibrations VALUES (1, 'cal', 'cal.toml', 'N/V', '{}', '[]', printf('%064d', 0),
                                     '2025-01-01T00:00:00.000Z', '2025-01-01T00:00:00.000Z', '');
    INSERT INTO correction_fits VALUES (1, 'window_deflection', 'poly', '[]', 0.001,
                                        '2025-01-01T00:00:00.000Z', '');
    INSERT INTO fit_coefficients VALUES (1, 0, 0.5), (1, 1, -0.25);
    INSERT INTO runs VALUES (1, 1, 1, 'op', '', '2025-01-01T00:00:00.000Z', '', '{}', 'mock',
                             '0.0.1', 'complete');
    INSERT INTO run_fits VALUES (1, 1);
  )sql");
  for (int r = 0; r < 6; ++r)
    for (int c = 0; c < 6; ++c)
      db.exec("INSERT INTO calibration_matrix VALUES (1, " + std::to_string(r) + ", " +
              std::to_string(c) + ", " + std::to_string(r * 6 + c) + ".5)");

  V1Data data;
  data.zero = testing::make_point(1, 1);
  data.measured = testing::make_point(1, 2);
  data.reduction = testing::make_reduction(2, 1, {1});
  SQLite::Statement insert(db, R"sql(
    INSERT INTO points (run_id, sequence, kind, speed_mps, rpm, manometer_h_m, manometer_h0_m,
      height_m, pitch_rad, gap_over_d, acquired_utc, notes, channel_count, scan_count, raw,
      calibration_id, fx, fy, fz, mx, my, mz, u_fx, u_fy, u_fz, u_mx, u_my, u_mz,
      cs, u_cs, cx, u_cx, cy, cz, cm, u_cm)
    VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?,
            ?, ?, ?, ?, ?, ?, ?, ?))sql");
  SQLite::Statement channel(db, "INSERT INTO point_channels VALUES (?, ?, ?, ?, ?, ?)");
  for (PointRecord* p : {&data.zero, &data.measured}) {
    insert.reset();
    insert.clearBindings();  // the zero point leaves the reduced columns NULL
    int k = 1;
    insert.bind(k++, static_cast<std::int64_t>(p->run_id));
    insert.bind(k++, p->sequence);
    insert.bind(k++, std::string(to_string(p->kind)));
    for (double v : {p->speed_mps, p->rpm, p->manometer_h_m, p->manometer_h0_m, p->height_m,
                     p->pitch_rad, p->gap_over_d})
      insert.bind(k++, v);
    insert.bind(k++, p->acquired_utc);
    insert.bind(k++, p->notes);
    insert.bind(k++, p->raw.channels);
    insert.bind(k++, p->raw.scans);
    const std::string blob = encode_counts(p->raw.counts);
    insert.bind(k++, blob.data(), static_cast<int>(blob.size()));
    if (p == &data.measured) {
      const auto& r = data.reduction;
      insert.bind(k++, 1);
      for (int i = 0; i < 6; ++i) insert.bind(k++, r.loads(i));
      for (int i = 0; i < 6; ++i) insert.bind(k++, r.u_loads(i));
      for (double v : {r.cs, r.u_cs, r.cx, r.u_cx, r.cy, r.cz, r.cm, r.u_cm}) insert.bind(k++, v);
    }
    insert.exec();
    p->id = db.getLastInsertRowid();
    for (int c = 0; c < p->raw.channels; ++c) {
      const auto i = static_cast<std::size_t>(c);
      channel.reset();
      channel.bind(1, static_cast<std::int64_t>(p->id));
      channel.bind(2, c);
      channel.bind(3, p->mean_v[i]);
      channel.bind(4, p->std_v[i]);
      channel.bind(5, p->raw.volts_per_count[i]);
      channel.bind(6, p->raw.volts_offset[i]);
      channel.exec();
    }
  }
  transaction.commit();
  return data;
}

void expect_same_point(const PointRecord& got, const PointRecord& want) {
  EXPECT_EQ(got.id, want.id);
  EXPECT_EQ(got.sequence, want.sequence);
  EXPECT_EQ(got.kind, want.kind);
  // Exact equality: REAL is an IEEE double, the migration copies it, nothing is reformatted.
  EXPECT_EQ(got.speed_mps, want.speed_mps);
  EXPECT_EQ(got.pitch_rad, want.pitch_rad);
  EXPECT_EQ(got.gap_over_d, want.gap_over_d);
  EXPECT_EQ(got.mean_v, want.mean_v);
  EXPECT_EQ(got.std_v, want.std_v);
  EXPECT_EQ(got.raw.volts_per_count, want.raw.volts_per_count);
  EXPECT_EQ(got.raw.counts, want.raw.counts);
}

std::string schema_sql(const std::filesystem::path& file) {
  SQLite::Database db(file.string(), SQLite::OPEN_READONLY);
  SQLite::Statement s(db, "SELECT type, name, sql FROM sqlite_schema ORDER BY type, name");
  std::string all;
  while (s.executeStep())
    all += s.getColumn(0).getString() + " " + s.getColumn(1).getString() + ": " +
           s.getColumn(2).getString() + "\n";
  return all;
}

TEST(Migrations, Version1DatabaseWithDataMigratesToCurrentIntact) {
  TempDir dir;
  const auto file = dir / "v1.tldb";
  V1Data data;
  {
    SQLite::Database db(file.string(), SQLite::OPEN_READWRITE | SQLite::OPEN_CREATE);
    create_schema_v1(db, "0.0.1");
    data = fill_v1(db);
  }
  Store store(file);
  EXPECT_EQ(store.database().schema_version(), current_schema_version());

  const auto points = store.points(1);
  ASSERT_EQ(points.size(), 2u);
  expect_same_point(points[0], data.zero);
  expect_same_point(points[1], data.measured);

  EXPECT_FALSE(store.current_reduction(data.zero.id).has_value()) << "a zero point got a reduction";
  const auto reductions = store.reductions(data.measured.id);
  ASSERT_EQ(reductions.size(), 1u);
  const auto& r = reductions[0];
  EXPECT_TRUE(r.is_current);
  EXPECT_EQ(r.calibration_id, std::optional<Id>(1));
  EXPECT_EQ(r.fit_ids, std::vector<Id>{1}) << "v1 reduced with the run's fits";
  EXPECT_EQ(r.loads, data.reduction.loads);
  EXPECT_EQ(r.u_loads, data.reduction.u_loads);
  EXPECT_EQ(r.cs, data.reduction.cs);
  EXPECT_EQ(r.u_cm, data.reduction.u_cm);
  EXPECT_EQ(r.speed_mps, data.measured.speed_mps);
  EXPECT_TRUE(std::isnan(r.u_cy)) << "v1 had no u_cy: unknown, not zero";
  EXPECT_TRUE(std::isnan(r.density_kgm3));

  const auto cal = store.calibration(1);
  ASSERT_TRUE(cal);
  EXPECT_EQ(cal->matrix(2, 3), 15.5);
  EXPECT_EQ(store.fit(1)->coefficients, (std::vector<double>{0.5, -0.25}));

  // The columns moved out of points are really gone, and later versions' tables exist.
  EXPECT_THROW(store.database().sql().exec("SELECT fx FROM points"), SQLite::Exception);
  EXPECT_EQ(store.database()
                .sql()
                .execAndGet("SELECT group_concat(version) FROM "
                            "(SELECT version FROM schema_history ORDER BY 1)")
                .getString(),
            "1,2,3,4,5,6,7,8");
  // Schema 8: no point stored before closes a zero reading (none was taken).
  EXPECT_EQ(store.database()
                .sql()
                .execAndGet("SELECT count(*) FROM points WHERE closes_zero_id IS NOT NULL")
                .getInt(),
            0);
  const auto report = store.database().check();
  EXPECT_EQ(report.integrity, "ok");
  EXPECT_TRUE(report.foreign_key_problems.empty());
}

TEST(Migrations, Version2DatabaseWithSeveralReductionsMigratesToCurrentIntact) {
  TempDir dir;
  const auto file = dir / "v2.tldb";
  V1Data data;
  {
    SQLite::Database db(file.string(), SQLite::OPEN_READWRITE | SQLite::OPEN_CREATE);
    db.exec("PRAGMA foreign_keys = ON");
    create_schema_v1(db, "0.0.1");
    data = fill_v1(db);
    migrate(db, file, 2);
    ASSERT_EQ(db.execAndGet("PRAGMA user_version").getInt(), 2);
    // Version 2 reprocessed the point with calibration 1 again: the old reduction is kept.
    db.exec("UPDATE reductions SET is_current = 0");
    db.exec(R"sql(INSERT INTO reductions (point_id, calibration_id, fx, fy, fz, mx, my, mz,
                    cs, created_utc, program_version, is_current)
                  VALUES (2, 1, 1, 2, 3, 4, 5, 6, -0.125, '2025-02-01T00:00:00.000Z', '0.0.2', 1))sql");
  }
  Store store(file);
  EXPECT_EQ(store.database().schema_version(), current_schema_version());
  const auto reductions = store.reductions(data.measured.id);
  ASSERT_EQ(reductions.size(), 2u);
  EXPECT_FALSE(reductions[0].is_current);
  EXPECT_EQ(reductions[0].loads, data.reduction.loads);
  EXPECT_TRUE(reductions[1].is_current);
  EXPECT_EQ(reductions[1].cs, -0.125);
  EXPECT_EQ(store.current_reduction(data.measured.id)->id, reductions[1].id);
  expect_same_point(*store.point(data.measured.id), data.measured);
  // Version 3's table works on the migrated file.
  PredictionRecord prediction;
  prediction.vehicle_sha256 = std::string(64, '0');  // vehicle 1's hash as v1 stored it
  prediction.panels_nt = 8;
  prediction.panels_nx = 20;
  EXPECT_GT(store.add_prediction(prediction), 0);
  EXPECT_EQ(store.database().check().integrity, "ok");
}

TEST(Migrations, Version3PredictionsOpenWithTheirErrorMissingAndNothingLost) {
  TempDir dir;
  const auto file = dir / "v3.tldb";
  {
    SQLite::Database db(file.string(), SQLite::OPEN_READWRITE | SQLite::OPEN_CREATE);
    db.exec("PRAGMA foreign_keys = ON");
    create_schema_v1(db, "0.0.1");
    fill_v1(db);
    migrate(db, file, 3);
    ASSERT_EQ(db.execAndGet("PRAGMA user_version").getInt(), 3);
    // A prediction as version 3 stored it: coefficients, no error.
    db.exec(R"sql(INSERT INTO predictions (vehicle_sha256, panels_nt, panels_nx, gap_over_d,
                    pitch_rad, cs, cm, cx, cy, cz, added_mass_json, solve_seconds, timing_json,
                    program_version, created_utc)
                  VALUES ('0000000000000000000000000000000000000000000000000000000000000000',
                    15, 60, 0.2, 0.0, 0.1485, -0.0123, 0.002, 0.0, -0.1485, '[[1]]', 0.5, '{}',
                    '0.3.0', '2025-03-01T00:00:00.000Z'))sql");
  }
  Store store(file);
  EXPECT_EQ(store.database().schema_version(), current_schema_version());
  const PredictionKey key{std::string(64, '0'), 15, 60, 0.2, 0.0, ""};
  const auto old = store.find_prediction(key);
  ASSERT_TRUE(old);
  EXPECT_EQ(old->cs, 0.1485);  // every value as stored
  EXPECT_EQ(old->cm, -0.0123);
  EXPECT_EQ(old->added_mass_json, "[[1]]");
  EXPECT_EQ(old->program_version, "0.3.0");
  // The error was never estimated: missing, not zero.
  for (double e : {old->cs_error, old->cm_error, old->cx_error, old->cz_error})
    EXPECT_TRUE(std::isnan(e));
  EXPECT_EQ(old->error_method, "");
  // A new prediction keeps its errors, and a missing one stays missing.
  PredictionRecord fresh = *old;
  fresh.panels_nt = 24;
  fresh.cs_error = 0.0012;
  fresh.cm_error = 0.0003;
  fresh.error_method = "3 meshes 24x60, 16x40, 10x26";
  fresh.program_version.clear();
  store.add_prediction(fresh);
  const auto back = store.find_prediction({std::string(64, '0'), 24, 60, 0.2, 0.0, ""});
  ASSERT_TRUE(back);
  EXPECT_EQ(back->cs_error, 0.0012);
  EXPECT_EQ(back->cm_error, 0.0003);
  EXPECT_TRUE(std::isnan(back->cx_error));
  EXPECT_EQ(back->error_method, "3 meshes 24x60, 16x40, 10x26");
  EXPECT_EQ(store.database().check().integrity, "ok");
}

// Version 5 -> 6 rebuilds the runs table: every run, its fits and its points stay; the runs
// become measurement runs; a point the recorder noted as out of range becomes clipped, the
// others ok, their per-channel counts unknown; and a session run (no vehicle) can be stored.
TEST(Migrations, Version5RunsAndPointsSurviveTheRunsRebuildAndClippedNotesBecomeTheFlag) {
  TempDir dir;
  const auto file = dir / "v5.tldb";
  V1Data data;
  {
    SQLite::Database db(file.string(), SQLite::OPEN_READWRITE | SQLite::OPEN_CREATE);
    db.exec("PRAGMA foreign_keys = ON");
    create_schema_v1(db, "0.0.1");
    data = fill_v1(db);
    migrate(db, file, 5);
    ASSERT_EQ(db.execAndGet("PRAGMA user_version").getInt(), 5);
    db.exec("UPDATE points SET notes = '1500 samples out of range (converter saturated)' "
            "WHERE id = " + std::to_string(data.measured.id));
  }
  Store store(file);
  EXPECT_EQ(store.database().schema_version(), current_schema_version());
  const auto run = store.run(1);
  ASSERT_TRUE(run);
  EXPECT_EQ(run->kind, RunKind::Measurement);
  EXPECT_EQ(run->vehicle_id, 1);
  EXPECT_EQ(run->status, RunStatus::Complete);
  EXPECT_EQ(run->fit_ids, (std::vector<Id>{1}));
  const auto measured = store.point(data.measured.id);
  ASSERT_TRUE(measured);
  expect_same_point(*measured, data.measured);
  EXPECT_EQ(measured->quality, PointQuality::Clipped);
  EXPECT_TRUE(measured->clipped.empty());  // not counted then: unknown, not zero
  EXPECT_EQ(store.point(data.zero.id)->quality, PointQuality::Ok);
  EXPECT_TRUE(store.current_reduction(data.measured.id));  // the points' reductions stay

  RunRecord session;
  session.kind = RunKind::Tare;
  const Id id = store.begin_run(session);
  EXPECT_EQ(store.run(id)->kind, RunKind::Tare);
  EXPECT_EQ(store.run(id)->vehicle_id, 0);
  // A measurement run without a vehicle is refused by the schema's CHECK.
  RunRecord no_vehicle;
  EXPECT_THROW(store.begin_run(no_vehicle), tl::StorageError);
  // (fill_v1's checksums are placeholders: the rebuild's integrity and references are checked)
  const auto check = store.database().check();
  EXPECT_EQ(check.integrity, "ok");
  EXPECT_TRUE(check.foreign_key_problems.empty());
}

TEST(Migrations, FreshAndMigratedDatabasesHaveTheSameSchema) {
  TempDir dir;
  {
    SQLite::Database db((dir / "old.tldb").string(), SQLite::OPEN_READWRITE | SQLite::OPEN_CREATE);
    create_schema_v1(db, "0.0.1");
  }
  { Store migrated(dir / "old.tldb"); }
  OpenOptions create;
  create.mode = OpenMode::CreateOrOpen;
  { Store fresh(dir / "new.tldb", create); }
  EXPECT_EQ(schema_sql(dir / "old.tldb"), schema_sql(dir / "new.tldb"));
}

TEST(Migrations, FailedMigrationLeavesTheOldVersionAndItsData) {
  TempDir dir;
  const auto file = dir / "broken.tldb";
  {
    SQLite::Database db(file.string(), SQLite::OPEN_READWRITE | SQLite::OPEN_CREATE);
    create_schema_v1(db, "0.0.1");
    fill_v1(db);
    // A v1 file damaged by hand: a point of a run that does not exist. The migration's
    // foreign_key_check must catch it and roll the step back.
    db.exec("PRAGMA foreign_keys = OFF; UPDATE points SET run_id = 77 WHERE sequence = 2");
  }
  try {
    Store store(file);
    FAIL() << "migrated a database with a dangling point";
  } catch (const tl::StorageError& e) {
    EXPECT_THAT(e.what(), HasSubstr(file.string()));
    EXPECT_THAT(e.what(), HasSubstr("left at version 1"));
  }
  SQLite::Database db(file.string(), SQLite::OPEN_READONLY);
  EXPECT_EQ(db.execAndGet("PRAGMA user_version").getInt(), 1);
  EXPECT_EQ(db.execAndGet("SELECT count(*) FROM points WHERE fx IS NOT NULL").getInt(), 1);
  EXPECT_FALSE(db.tableExists("reductions"));
}

}  // namespace
}  // namespace tl::db
