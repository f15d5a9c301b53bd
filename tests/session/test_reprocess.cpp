// Reprocessing a run with another calibration: the raw scans reduced again give the right answer.
#include <gtest/gtest.h>

#include <cmath>

#include "session/export_table.hpp"
#include "session/reprocess.hpp"
#include "session/session.hpp"
#include "common/error.hpp"
#include "daq/mock_tunnel.hpp"
#include "db/store.hpp"
#include "model/io/vehicle_file.hpp"
#include "calibration/dynamometer.hpp"
#include "tests/session/session_fixtures.hpp"

using namespace tl;

namespace {
class Reprocess : public session::testing::SessionFixture {};
}  // namespace

// The day every lab has once: the balance is rebuilt and its bridge amplifiers re-set, and a run
// is recorded with last month's calibration. The raw scans are kept, so calibrating the rebuilt
// balance and reprocessing the run must give the coefficients a fresh calibration would have.
TEST_F(Reprocess, ARunRecordedWithAStaleCalibrationComesRightWithTheNewOne) {
  auto cal = calibration_script();
  auto tare = tare_script();
  auto run = run_script("speed = 20\ngap_over_d = [0.3, 0.8]\npitch_deg = [0, 10]\n");
  db::Store store = open_store();

  auto config = session::consistent_mock_config(run.header.mock, run.header.rig);
  daq::MockTunnel old_balance(config);
  const auto stale = session::Session({store, old_balance, &old_balance}, cal.header, {})
                         .calibrate(std::get<session::CalibrationScript>(cal.body));
  // The window deflection belongs to the window, not the balance: the tare stays valid.
  session::Session({store, old_balance, &old_balance}, tare.header, {})
      .tare(std::get<session::TareScript>(tare.body));

  // Each cell's amplifier now gives 5-25 % more volts for the same load: loads = C' · volts.
  config.c_true = config.c_true * Load6(0.85, 0.9, 0.8, 0.9, 0.75, 0.95).asDiagonal();
  daq::MockTunnel rebuilt(config);
  const auto recorded = session::Session({store, rebuilt, &rebuilt}, run.header, {})
                            .measure(std::get<session::RunScript>(run.body));
  ASSERT_TRUE(recorded.complete);
  const auto fresh = session::Session({store, rebuilt, &rebuilt}, cal.header, {})
                         .calibrate(std::get<session::CalibrationScript>(cal.body));
  ASSERT_NE(fresh.id, stale.id);

  session::Predictor predictor(model::load_vehicle((dir / "vehicle.toml").string()));
  const auto before = session::export_rows(store.database().path(), recorded.id);
  ASSERT_EQ(before.size(), 4u);
  for (const auto& row : before) {
    ASSERT_EQ(row.calibration, std::optional<db::Id>(stale.id));
    const auto want = session::testing::injected_coefficients(
        predictor, run.header.mock, row.pitch_deg, *row.cs_pred, *row.cm_pred);
    // The stale calibration reads 11-33 % high on the cells: well outside the 3 u band the
    // reprocessed values are held to below, or that check would prove nothing. 5 u, not more:
    // at gap/D 0.8 the coarse spheroid's Cs is small and so is the stale error on it (6 u since
    // the panel code's surface gradient was corrected, issue 10).
    EXPECT_GT(std::abs(row.cs - want.cs), 5 * row.u_cs) << "point " << row.point;
  }

  const auto result = session::reprocess_run(store, recorded.id, fresh.id, {}, "");
  ASSERT_EQ(result.reductions.size(), before.size());
  EXPECT_TRUE(result.calibration_has_statistics);
  store.add_reductions(result.reductions);

  const auto after = session::export_rows(store.database().path(), recorded.id);
  ASSERT_EQ(after.size(), before.size());
  for (std::size_t i = 0; i < after.size(); ++i) {
    const auto& row = after[i];
    SCOPED_TRACE("point " + std::to_string(row.point));
    EXPECT_EQ(row.calibration, std::optional<db::Id>(fresh.id));
    const auto want = session::testing::injected_coefficients(
        predictor, run.header.mock, row.pitch_deg, *row.cs_pred, *row.cm_pred);
    // Within 3 stated standard uncertainties, as for a run recorded with the right calibration
    // (Chain.ReducedCoefficientsEqualTheInjectedPredictionPlusTheViscousTerm).
    EXPECT_NEAR(row.cs, want.cs, 3 * row.u_cs);
    EXPECT_NEAR(row.cm, want.cm, 3 * row.u_cm);
    // The stale reductions (as taken, and drift-corrected once the position was closed) are
    // kept beside the new one, no longer current.
    const auto all = store.reductions(row.point_id);
    ASSERT_EQ(all.size(), 3u);
    EXPECT_FALSE(all[0].is_current);
    EXPECT_FALSE(all[1].is_current);
    EXPECT_EQ(all[1].calibration_id, std::optional<db::Id>(stale.id));
    EXPECT_DOUBLE_EQ(all[1].cs, before[i].cs);
    EXPECT_TRUE(all[2].is_current);
  }
}

// Reprocessing with the calibration and fits a run was recorded with changes nothing, down to the
// uncertainties, also for points at different speeds and a speed set by the tunnel's RPM.
TEST_F(Reprocess, WithTheSameInputsGivesTheSameCoefficientsAndUncertainties) {
  auto run = run_script(
      "deflection_fit = \"none\"\n"
      "[[run.point]]\ngap_over_d = 0.3\nspeed = 10\n"
      "[[run.point]]\ngap_over_d = 0.3\nspeed = 20\n"
      "[[run.point]]\ngap_over_d = 0.5\nrpm = 700\n");
  db::Store store = open_store();
  db::Id calibration = 0;
  const auto r = calibrate_and_measure(store, run, &calibration);
  ASSERT_TRUE(r.complete);
  // The RPM line is one of the run's fits, so the speed of the RPM point is traceable.
  ASSERT_TRUE(store.latest_fit(db::FitKind::TunnelSpeed));
  const auto before = session::export_rows(store.database().path(), r.id);
  ASSERT_EQ(before.size(), 3u);
  const auto again = session::reprocess_run(store, r.id, calibration, {}, "");
  ASSERT_EQ(again.reductions.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    SCOPED_TRACE("point " + std::to_string(before[i].point));
    const auto& now = again.reductions[i];
    // The means are recomputed from the stored counts, in another order: rounding only.
    EXPECT_NEAR(now.cs, before[i].cs, 1e-9 * std::abs(before[i].cs));
    EXPECT_NEAR(now.cm, before[i].cm, 1e-9 * std::abs(before[i].cm));
    // u comes from variances summed from the counts in another order, then square roots:
    // 1e-6 relative is far above that rounding and far below any changed input (≥ 1 %).
    EXPECT_NEAR(now.u_cs, before[i].u_cs, 1e-6 * before[i].u_cs);
    EXPECT_NEAR(now.u_cm, before[i].u_cm, 1e-6 * before[i].u_cm);
  }
}

// The dynamometer's mounting is part of the run: a rig whose balance axes are not the thesis's
// is reduced again as it was recorded (the rotation is stored in the run's configuration).
TEST_F(Reprocess, ARigWithAnotherMountingIsReducedAgainAsItWasRecorded) {
  auto run = run_script(
      "deflection_fit = \"none\"\n"
      "[[run.point]]\ngap_over_d = 0.3\npitch_deg = 5\nspeed = 10\n");
  // The balance turned a quarter turn about the shaft instead of the thesis's half turn.
  Eigen::Matrix3d quarter;
  quarter << 0, -1, 0, 1, 0, 0, 0, 0, 1;
  run.header.rig.dynamometer_rotation = quarter;
  ASSERT_FALSE(quarter.isApprox(calibration::DynamometerFrame::default_rotation()));
  db::Store store = open_store();
  db::Id calibration = 0;
  const auto r = calibrate_and_measure(store, run, &calibration);
  ASSERT_TRUE(r.complete);
  const auto before = session::export_rows(store.database().path(), r.id);
  ASSERT_EQ(before.size(), 1u);
  const auto again = session::reprocess_run(store, r.id, calibration, {}, "");
  ASSERT_EQ(again.reductions.size(), 1u);
  // Rounding only, as in the test above; the thesis's rotation instead would move the pitched
  // model's Cm and Cs by far more (its x and y axes point the other way).
  EXPECT_NEAR(again.reductions[0].cs, before[0].cs, 1e-9 * std::abs(before[0].cs));
  EXPECT_NEAR(again.reductions[0].cm, before[0].cm, 1e-9 * std::abs(before[0].cm));
}

TEST_F(Reprocess, NamesWhatIsMissingAndStoresNothing) {
  auto run = run_script("speed = 20\ndeflection_fit = \"none\"\ngap_over_d = [0.3]\n");
  db::Store store = open_store();
  db::Id calibration = 0;
  const auto r = calibrate_and_measure(store, run, &calibration);
  EXPECT_THROW(session::reprocess_run(store, r.id, calibration + 7, {}, ""), tl::InputError);
  EXPECT_THROW(session::reprocess_run(store, r.id + 7, calibration, {}, ""), tl::InputError);

  // A run whose configuration lost its reduction settings cannot be reduced again: say which.
  store.database().sql().exec("UPDATE runs SET configuration_json = '{}' WHERE id = " +
                              std::to_string(r.id));
  try {
    session::reprocess_run(store, r.id, calibration, {}, "");
    ADD_FAILURE() << "a run without reduction settings was reprocessed";
  } catch (const tl::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("reduction"), std::string::npos) << e.what();
  }
  const auto points = session::export_rows(store.database().path(), r.id);
  ASSERT_EQ(points.size(), 1u);
  EXPECT_EQ(store.reductions(points[0].point_id).size(), 2u);  // the recorder's two only
}
