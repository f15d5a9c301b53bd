// The predicted curve a run adds between its measured gaps, for the plots beside the points.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <sstream>

#include "common/number_format.hpp"
#include "session/export_table.hpp"
#include "session/predictor.hpp"
#include "session/session.hpp"
#include "common/error.hpp"
#include "daq/mock_tunnel.hpp"
#include "db/reader.hpp"
#include "model/io/vehicle_file.hpp"
#include "tests/session/session_fixtures.hpp"

using namespace tl;

namespace {

class PredictionCurve : public session::testing::SessionFixture {};

TEST(PredictionCurveGaps, LieStrictlyBetweenTheMeasuredGapsEvenlyInLogGap) {
  const auto g = session::prediction_curve_gaps(0.15, 1.0, 4);
  ASSERT_EQ(g.size(), 4u);
  // Five equal steps in log(gap/D) from 0.15 to 1.0: each ratio is (1/0.15)^(1/5).
  const double step = std::pow(1.0 / 0.15, 1.0 / 5.0);
  double previous = 0.15;
  for (double x : g) {
    EXPECT_NEAR(x / previous, step, 1e-12);  // rounding of exp/log only
    previous = x;
  }
  EXPECT_NEAR(1.0 / previous, step, 1e-12);
  EXPECT_TRUE(session::prediction_curve_gaps(0.3, 0.3, 5).empty());
  EXPECT_TRUE(session::prediction_curve_gaps(0.8, 0.3, 5).empty());
  EXPECT_TRUE(session::prediction_curve_gaps(0.3, 0.8, 0).empty());
}

TEST_F(PredictionCurve, ARunStoresTheCurveOfEachPitchBetweenItsMeasuredGaps) {
  auto cal = calibration_script();
  auto run = run_script(
      "speed = 20\ndeflection_fit = \"none\"\ngap_over_d = [0.3, 0.8]\npitch_deg = [0, 10]\n"
      "prediction_curve = 3\n");
  const auto& plan = std::get<session::RunScript>(run.body);
  ASSERT_EQ(plan.prediction_curve, 3);
  db::Store store = open_store();
  daq::MockTunnel mock(session::consistent_mock_config(run.header.mock, run.header.rig));
  session::Session({store, mock, &mock}, cal.header, {})
      .calibrate(std::get<session::CalibrationScript>(cal.body));
  std::vector<std::string> said;
  session::Observer obs;
  obs.message = [&](const std::string& m) { said.push_back(m); };
  const auto out = session::Session({store, mock, &mock}, run.header, obs).measure(plan);
  ASSERT_TRUE(out.complete);

  db::Reader reader(dir / "t.db");
  const auto vehicle = reader.vehicle(reader.run(out.id)->vehicle_id);
  session::Predictor predictor(model::load_vehicle((dir / "vehicle.toml").string()));
  const int nt = predictor.vehicle().nt, nx = predictor.vehicle().nx;
  const auto stored = reader.predictions(vehicle->geometry_sha256, nt, nx);
  // 2 measured gaps + 3 between them, at each of 2 pitch angles.
  ASSERT_EQ(stored.size(), 10u);
  const auto curve = session::prediction_curve_gaps(0.3, 0.8, 3);
  for (std::size_t i = 0; i < stored.size(); ++i) {
    const auto& p = stored[i];
    const double want_pitch = i < 5 ? 0.0 : 10.0 * M_PI / 180;
    const double want_gap = i % 5 == 0 ? 0.3 : i % 5 == 4 ? 0.8 : curve[i % 5 - 1];
    EXPECT_NEAR(p.pitch_rad, want_pitch, 1e-12) << i;
    EXPECT_NEAR(p.gap_over_d, want_gap, 1e-12) << i;
    // Each stored value is the prediction of the configuration it is stored under (the BIEM
    // is deterministic: the same solve gives the same bits).
    const auto fresh = predictor.predict(p.gap_over_d, p.pitch_rad);
    EXPECT_EQ(p.cs, fresh.coefficients.cs) << i;
    EXPECT_EQ(p.cm, fresh.coefficients.cm) << i;
    // 10x20 has no room for two coarser meshes of 8 around: the error is missing, and the
    // stored method says why, never a number made up.
    EXPECT_TRUE(std::isnan(p.cs_error)) << i;
    EXPECT_NE(p.error_method.find("below the 8x8"), std::string::npos) << p.error_method;
  }
  bool announced = false;
  for (const auto& m : said) announced |= m.find("prediction curve at pitch 10.0 deg: 3") == 0;
  EXPECT_TRUE(announced) << "the session did not say what it computed";
}

TEST_F(PredictionCurve, AnAccuracyChoosesOneMeshForTheRunAndEachPredictionKeepsItsError) {
  auto cal = calibration_script();
  auto run = run_script(
      "speed = 20\ndeflection_fit = \"none\"\ngap_over_d = [0.3, 0.8]\nprediction_curve = 0\n"
      "accuracy = \"30%\"\n");
  db::Store store = open_store();
  daq::MockTunnel mock(session::consistent_mock_config(run.header.mock, run.header.rig));
  session::Session({store, mock, &mock}, cal.header, {})
      .calibrate(std::get<session::CalibrationScript>(cal.body));
  std::vector<std::string> said;
  session::Observer obs;
  obs.message = [&](const std::string& m) { said.push_back(m); };
  const auto out =
      session::Session({store, mock, &mock}, run.header, obs).measure(std::get<session::RunScript>(run.body));
  ASSERT_TRUE(out.complete);
  // The vehicle's 10x20 is too coarse for two coarser meshes; the choice is made at the gap
  // nearest the wall and said.
  std::string choice;
  for (const auto& m : said)
    if (m.rfind("accuracy 30 %: ", 0) == 0) choice = m;
  ASSERT_FALSE(choice.empty()) << "the session did not say which mesh it chose";
  EXPECT_NE(choice.find("chosen at gap/D 0.300"), std::string::npos) << choice;
  int nt = 0, nx = 0;
  ASSERT_EQ(std::sscanf(choice.c_str(), "accuracy 30 %%: %dx%d", &nt, &nx), 2) << choice;
  EXPECT_GE(nt, 18);
  db::Reader reader(dir / "t.db");
  const auto vehicle = reader.vehicle(reader.run(out.id)->vehicle_id);
  const auto stored = reader.predictions(vehicle->geometry_sha256, nt, nx);
  ASSERT_EQ(stored.size(), 2u);  // both configurations at the one chosen mesh
  for (const auto& p : stored) {
    ASSERT_TRUE(std::isfinite(p.cs_error)) << p.error_method;
    EXPECT_GT(p.cs_error, 0.0);
    EXPECT_NE(p.error_method.find("5 meshes"), std::string::npos) << p.error_method;
  }
  // Met where it was chosen; farther from the wall the error is smaller still.
  EXPECT_LE(stored[0].cs_error, 0.30 * stored[0].cs);

  // The export carries each prediction's error beside it, read from the store.
  const auto table = session::export_table(store.database().path(), out.id);
  const auto& rows = table.rows;
  ASSERT_FALSE(rows.empty());
  for (const auto& row : rows) {
    ASSERT_TRUE(row.cs_pred_error) << "point " << row.point;
    const auto& p = std::abs(row.gap_over_d - stored[0].gap_over_d) < 1e-9 ? stored[0] : stored[1];
    EXPECT_EQ(*row.cs_pred_error, p.cs_error);
    EXPECT_EQ(*row.cs_pred, p.cs);
  }
  std::ostringstream csv;
  session::write_csv(table, units::LabUnits{}, csv);
  const std::string text = csv.str();
  EXPECT_NE(text.find(",Cs_pred,Cs_pred_error,Cm_pred,Cm_pred_error,"), std::string::npos) << text;
  EXPECT_NE(text.find(format_round_trip(*rows[0].cs_pred) + "," +
                      format_round_trip(*rows[0].cs_pred_error) + ","),
            std::string::npos)
      << text;
}

TEST_F(PredictionCurve, ZeroMeansNoneAndANegativeCountIsRefusedWithItsLine) {
  auto run = run_script(
      "speed = 20\ndeflection_fit = \"none\"\ngap_over_d = [0.3, 0.8]\nprediction_curve = 0\n");
  db::Store store = open_store();
  const auto out = calibrate_and_measure(store, run);
  db::Reader reader(dir / "t.db");
  const auto vehicle = reader.vehicle(reader.run(out.id)->vehicle_id);
  EXPECT_EQ(reader.predictions(vehicle->geometry_sha256, 10, 20).size(), 2u);

  try {
    run_script("speed = 20\ngap_over_d = [0.3]\nprediction_curve = -2\n");
    ADD_FAILURE() << "a negative prediction_curve was accepted";
  } catch (const tl::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("s.toml:8: run.prediction_curve"), std::string::npos)
        << e.what();
  }
}

}  // namespace
