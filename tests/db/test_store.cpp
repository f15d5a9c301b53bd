// The store: every record kind round-trips exactly, each write is all-or-nothing, reprocessing
// keeps the old reduction, predictions are found again.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "common/error.hpp"
#include "common/version.hpp"
#include "db/hashes.hpp"
#include "db/store.hpp"
#include "tests/db/db_fixtures.hpp"

namespace tl::db {
namespace {

using ::testing::HasSubstr;
using testing::TempDir;

OpenOptions create() {
  OpenOptions o;
  o.mode = OpenMode::CreateOrOpen;
  return o;
}

int count(Store& store, const std::string& table) {
  return store.database().sql().execAndGet("SELECT count(*) FROM " + table).getInt();
}

class StoreTest : public ::testing::Test {
 protected:
  TempDir dir;
  Store store{dir / "lab.tldb", create()};
  testing::Seeded ids = testing::seed(store);
};

TEST_F(StoreTest, EveryRecordKindRoundTripsBitExact) {
  const auto vehicle = store.vehicle(ids.vehicle);
  ASSERT_TRUE(vehicle);
  const auto want_vehicle = testing::make_vehicle("csdl");
  EXPECT_EQ(vehicle->geometry_text, want_vehicle.geometry_text);
  EXPECT_EQ(vehicle->geometry_sha256, sha256_hex(want_vehicle.geometry_text));
  EXPECT_EQ(vehicle->frontal_area_m2, want_vehicle.frontal_area_m2);
  EXPECT_EQ(store.vehicle_by_hash(vehicle->geometry_sha256)->id, ids.vehicle);

  const auto cal = store.calibration(ids.calibration);
  ASSERT_TRUE(cal);
  const auto want_cal = testing::make_calibration("balance-2026-12", 1.0);
  EXPECT_EQ(cal->matrix, want_cal.matrix);  // every element exact: REAL keeps all 64 bits
  EXPECT_EQ(cal->cases_json, want_cal.cases_json);
  EXPECT_EQ(cal->report_json, want_cal.report_json);
  EXPECT_EQ(cal->calibrated_utc, want_cal.calibrated_utc);
  EXPECT_EQ(cal->checksum, calibration_checksum(want_cal.matrix, want_cal.cases_json));

  const auto fit = store.fit(ids.fit);
  ASSERT_TRUE(fit);
  EXPECT_EQ(fit->kind, FitKind::WindowDeflection);
  EXPECT_EQ(fit->coefficients, (std::vector<double>{0.01, -0.002, 0.0003}));
  EXPECT_EQ(fit->residual, 1e-4);

  const auto run = store.run(ids.run);
  ASSERT_TRUE(run);
  EXPECT_EQ(run->status, RunStatus::Open);
  EXPECT_EQ(run->fit_ids, std::vector<Id>{ids.fit});
  EXPECT_EQ(run->calibration_id, std::optional<Id>(ids.calibration));
  EXPECT_EQ(run->operator_name, "A. Student");
  EXPECT_FALSE(run->started_utc.empty());

  const PointRecord want = testing::make_point(ids.run, 1);
  const ReductionRecord want_r = testing::make_reduction(1, ids.calibration, {ids.fit});
  const Id point_id = store.add_point(want, want_r);
  const auto got = store.point(point_id);
  ASSERT_TRUE(got);
  EXPECT_EQ(got->raw.counts, want.raw.counts);
  EXPECT_EQ(got->raw.channels, 6);
  EXPECT_EQ(got->raw.scans, 500);
  EXPECT_EQ(got->raw.volts_per_count, want.raw.volts_per_count);
  EXPECT_EQ(got->raw.volts_offset, want.raw.volts_offset);
  EXPECT_EQ(got->mean_v, want.mean_v);
  EXPECT_EQ(got->std_v, want.std_v);
  EXPECT_EQ(got->speed_mps, want.speed_mps);
  EXPECT_EQ(got->manometer_h_m, want.manometer_h_m);
  EXPECT_EQ(got->height_m, want.height_m);
  EXPECT_EQ(got->kind, PointKind::Zero);
  EXPECT_EQ(got->acquired_utc, want.acquired_utc);
  EXPECT_TRUE(store.point(point_id, false)->raw.counts.empty());

  const auto r = store.current_reduction(point_id);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->loads, want_r.loads);
  EXPECT_EQ(r->u_loads, want_r.u_loads);
  EXPECT_EQ(r->cs, want_r.cs);
  EXPECT_EQ(r->u_cy, want_r.u_cy);
  EXPECT_EQ(r->cm, want_r.cm);
  EXPECT_EQ(r->density_kgm3, want_r.density_kgm3);
  EXPECT_EQ(r->fit_ids, std::vector<Id>{ids.fit});
  EXPECT_EQ(r->program_version, tl::kVersion);
  EXPECT_TRUE(r->is_current);

  // REAL, not text: the shell and any exporter read numbers.
  EXPECT_EQ(store.database().sql().execAndGet("SELECT typeof(speed_mps) FROM points").getString(),
            "real");
  EXPECT_EQ(store.database()
                .sql()
                .execAndGet("SELECT typeof(value) FROM calibration_matrix "
                            "LIMIT 1")
                .getString(),
            "real");
}

TEST_F(StoreTest, SameGeometryIsStoredOnce) {
  auto again = testing::make_vehicle("csdl");
  again.name = "CSDL model, second entry";
  EXPECT_EQ(store.add_vehicle(again), ids.vehicle);
  auto other = testing::make_vehicle("csdl");
  other.geometry_text += "# one more comment\n";
  EXPECT_NE(store.add_vehicle(other), ids.vehicle);
  EXPECT_EQ(count(store, "vehicles"), 2);
}

TEST_F(StoreTest, CheckFindsATamperedCalibrationAndGeometry) {
  EXPECT_TRUE(store.database().check().ok());
  // One ulp in one matrix element, as a stray UPDATE in the shell could do.
  store.database().sql().exec(
      "UPDATE calibration_matrix SET value = value * (1 + 2.3e-16) WHERE row = 2 AND col = 2");
  store.database().sql().exec("UPDATE vehicles SET geometry_text = geometry_text || ' '");
  const auto report = store.database().check();
  EXPECT_EQ(report.integrity, "ok");
  ASSERT_EQ(report.checksum_problems.size(), 2u);
  EXPECT_THAT(report.checksum_problems[0], HasSubstr("vehicle"));
  EXPECT_THAT(report.checksum_problems[1], HasSubstr("calibration"));
  EXPECT_FALSE(report.ok());
}

// The schema's CHECK keeps row and col in 0..5, but a damaged or hostile file need not obey it
// (SQLite checks constraints on writing, not on reading): `db check` wrote such an element past
// the end of its 6×6 matrix (a stack overflow under AddressSanitizer, fuzz_db_check's input).
TEST_F(StoreTest, CheckReportsAMatrixElementOutsideSixBySixWithoutWritingIt) {
  auto& sql = store.database().sql();
  sql.exec("PRAGMA ignore_check_constraints = ON");
  sql.exec("UPDATE calibration_matrix SET row = 100000 WHERE row = 5 AND col = 5");
  sql.exec("PRAGMA ignore_check_constraints = OFF");
  const auto report = store.database().check();
  ASSERT_EQ(report.checksum_problems.size(), 1u);
  EXPECT_THAT(report.checksum_problems[0],
              HasSubstr("matrix has an element at (100000, 5), outside rows and columns 0 to 5"));
  EXPECT_FALSE(report.ok());
}

TEST_F(StoreTest, InconsistentRawScansAreRefusedAndNothingIsStored) {
  auto short_raw = testing::make_point(ids.run, 1);
  short_raw.raw.counts.pop_back();
  try {
    store.add_point(short_raw);
    FAIL() << "stored raw scans with a count missing";
  } catch (const tl::StorageError& e) {
    EXPECT_THAT(e.what(), HasSubstr("2999 counts, expected channels x scans = 3000"));
  }
  auto missing_gain = testing::make_point(ids.run, 1);
  missing_gain.raw.volts_per_count.pop_back();
  EXPECT_THROW(store.add_point(missing_gain), tl::StorageError);
  EXPECT_EQ(count(store, "points"), 0);
  EXPECT_EQ(count(store, "point_channels"), 0);
}

TEST_F(StoreTest, AFailedPointLeavesNoRowsBehindAndTheEarlierPointUntouched) {
  const auto first = testing::make_point(ids.run, 2);
  const Id first_id = store.add_point(first, testing::make_reduction(2, ids.calibration));
  // Same sequence number again: refused by UNIQUE(run_id, sequence) after nothing else.
  EXPECT_THROW(store.add_point(testing::make_point(ids.run, 2)), tl::StorageError);
  // The reduction names a calibration that does not exist: the point row, its channels and
  // the reduction must all be rolled back together.
  EXPECT_THROW(store.add_point(testing::make_point(ids.run, 3), testing::make_reduction(3, 999)),
               tl::StorageError);
  EXPECT_EQ(count(store, "points"), 1);
  EXPECT_EQ(count(store, "point_channels"), 6);
  EXPECT_EQ(count(store, "reductions"), 1);
  EXPECT_EQ(store.point(first_id)->raw.counts, first.raw.counts);
}

TEST_F(StoreTest, ReprocessingAddsANewCurrentReductionAndKeepsTheOld) {
  const Id cal2 = store.add_calibration(testing::make_calibration("balance-2027-01", 1.01));
  std::vector<Id> point_ids;
  for (int seq = 1; seq <= 3; ++seq)
    point_ids.push_back(store.add_point(testing::make_point(ids.run, seq),
                                        testing::make_reduction(seq, ids.calibration)));
  // What `tunnellab reprocess` does: read the raw scans, reduce again, store beside.
  std::vector<ReductionRecord> again;
  for (const auto& p : store.points(ids.run)) {
    ASSERT_EQ(p.raw.counts.size(), 3000u);
    auto r = testing::make_reduction(p.sequence, cal2);
    r.point_id = p.id;
    r.loads *= 1.01;
    again.push_back(r);
  }
  const auto new_ids = store.add_reductions(again);
  ASSERT_EQ(new_ids.size(), 3u);
  for (std::size_t i = 0; i < point_ids.size(); ++i) {
    const auto all = store.reductions(point_ids[i]);
    ASSERT_EQ(all.size(), 2u);
    EXPECT_EQ(all[0].calibration_id, std::optional<Id>(ids.calibration));
    EXPECT_FALSE(all[0].is_current);
    EXPECT_EQ(all[1].calibration_id, std::optional<Id>(cal2));
    EXPECT_TRUE(all[1].is_current);
    EXPECT_EQ(store.current_reduction(point_ids[i])->id, new_ids[i]);
  }
  const auto reduced = store.reduced_points(ids.run);
  ASSERT_EQ(reduced.size(), 3u);
  EXPECT_EQ(reduced[2].reduction->calibration_id, std::optional<Id>(cal2));
}

TEST_F(StoreTest, ReprocessingIsAllOrNothing) {
  const Id p1 =
      store.add_point(testing::make_point(ids.run, 1), testing::make_reduction(1, ids.calibration));
  auto good = testing::make_reduction(1, ids.calibration);
  good.point_id = p1;
  auto bad = good;
  bad.point_id = 12345;  // no such point
  const std::vector<ReductionRecord> batch{good, bad};
  EXPECT_THROW(store.add_reductions(batch), tl::StorageError);
  EXPECT_EQ(store.reductions(p1).size(), 1u);
  EXPECT_TRUE(store.current_reduction(p1)->is_current);
}

TEST_F(StoreTest, TextIsBoundNotSpliced) {
  RunRecord run;
  run.vehicle_id = ids.vehicle;
  run.operator_name = "O'Brien\"; DROP TABLE runs; --";
  run.notes = "pitch 2°, gap/D ½ — Reynolds 1e5\n'quoted'";
  const Id id = store.begin_run(run);
  EXPECT_EQ(store.run(id)->operator_name, run.operator_name);
  EXPECT_EQ(store.run(id)->notes, run.notes);
  EXPECT_EQ(store.runs().size(), 2u);
}

TEST_F(StoreTest, UnknownUncertaintyIsNullButUnknownMeasurementIsRefused) {
  auto r = testing::make_reduction(1, ids.calibration);
  r.u_cm = std::numeric_limits<double>::quiet_NaN();
  const Id p = store.add_point(testing::make_point(ids.run, 1), r);
  EXPECT_TRUE(std::isnan(store.current_reduction(p)->u_cm));
  EXPECT_TRUE(store.database().sql().execAndGet("SELECT u_cm FROM reductions").isNull());

  auto nan_speed = testing::make_point(ids.run, 2);
  nan_speed.speed_mps = std::numeric_limits<double>::quiet_NaN();
  try {
    store.add_point(nan_speed);
    FAIL() << "stored a point without its speed";
  } catch (const tl::StorageError& e) {
    EXPECT_THAT(e.what(), HasSubstr("points.speed_mps"));
  }
}

TEST_F(StoreTest, FinishingARunRecordsStatusTimeAndNotes) {
  store.finish_run(ids.run, RunStatus::Aborted, "pump tripped at point 12");
  const auto run = store.run(ids.run);
  EXPECT_EQ(run->status, RunStatus::Aborted);
  EXPECT_FALSE(run->finished_utc.empty());
  EXPECT_EQ(run->notes, "pump tripped at point 12");
  EXPECT_THROW(store.finish_run(999, RunStatus::Complete), tl::StorageError);
  EXPECT_THROW(store.finish_run(ids.run, RunStatus::Open), tl::StorageError);
}

TEST_F(StoreTest, PredictionIsFoundForItsOwnConfigurationOnly) {
  PredictionRecord p;
  p.vehicle_sha256 = store.vehicle(ids.vehicle)->geometry_sha256;
  p.panels_nt = 16;
  p.panels_nx = 40;
  p.gap_over_d = 0.3;
  p.pitch_rad = 0.0349;
  p.cs = -0.21;
  p.cm = 0.012;
  p.added_mass_json = R"({"m11": 0.1})";
  p.solve_seconds = 1.5;
  const Id id = store.add_prediction(p);
  EXPECT_EQ(store.add_prediction(p), id) << "the same configuration was stored twice";

  PredictionKey key{p.vehicle_sha256, 16, 40, 0.1 + 0.2, 0.0349, tl::kVersion};  // 0.1+0.2 != 0.3
  const auto found = store.find_prediction(key);
  ASSERT_TRUE(found);
  EXPECT_EQ(found->id, id);
  EXPECT_EQ(found->cs, -0.21);
  EXPECT_EQ(found->added_mass_json, p.added_mass_json);

  auto other = key;
  other.panels_nx = 41;
  EXPECT_FALSE(store.find_prediction(other));
  other = key;
  other.gap_over_d = 0.301;  // the next step of a sweep
  EXPECT_FALSE(store.find_prediction(other));
  other = key;
  other.program_version = "0.0.0-older";
  EXPECT_FALSE(store.find_prediction(other));
  other.program_version = "";
  EXPECT_TRUE(store.find_prediction(other));

  auto unknown_vehicle = p;
  unknown_vehicle.vehicle_sha256 = std::string(64, 'a');
  EXPECT_THROW(store.add_prediction(unknown_vehicle), tl::StorageError);
}

}  // namespace
}  // namespace tl::db
