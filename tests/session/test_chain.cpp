// The whole chain with the mock tunnel: a known load goes in, the same coefficient comes out.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "session/crossflow.hpp"
#include "session/export_table.hpp"
#include "session/script.hpp"
#include "session/session.hpp"
#include "common/error.hpp"
#include "daq/mock_tunnel.hpp"
#include "db/store.hpp"
#include "model/io/vehicle_file.hpp"
#include "common/read_file.hpp"
#include "tests/session/session_fixtures.hpp"

using namespace tl;

namespace {
class Chain : public session::testing::SessionFixture {};
}  // namespace

TEST_F(Chain, ReducedCoefficientsEqualTheInjectedPredictionPlusTheViscousTerm) {
  auto cal = calibration_script();
  auto tare = tare_script();
  auto run = run_script(
      "speed = 20\n"
      "gap_over_d = [0.3, 0.8]\npitch_deg = [0, 10, -10]\n");

  db::Store store = open_store();
  daq::MockTunnel mock(session::consistent_mock_config(run.header.mock, run.header.rig));

  session::Session({store, mock, &mock}, cal.header, {})
      .calibrate(std::get<session::CalibrationScript>(cal.body));
  session::Session({store, mock, &mock}, tare.header, {})
      .tare(std::get<session::TareScript>(tare.body));
  const auto& plan = std::get<session::RunScript>(run.body);
  std::vector<session::PointReport> reports;
  session::Observer obs;
  obs.point_done = [&](const session::PointReport& r) { reports.push_back(r); };
  const auto out = session::Session({store, mock, &mock}, run.header, obs).measure(plan);
  ASSERT_TRUE(out.complete);
  ASSERT_EQ(reports.size(), 6u);

  session::Predictor predictor(model::load_vehicle((dir / "vehicle.toml").string()));
  for (const auto& r : reports) {
    SCOPED_TRACE("gap/D " + std::to_string(r.gap_over_d) + ", pitch " +
                 std::to_string(r.pitch_deg));
    const auto want = session::testing::injected_coefficients(predictor, run.header.mock,
                                                              r.pitch_deg, *r.cs_pred, *r.cm_pred);
    const double cs_expected = want.cs, cm_expected = want.cm;
    // The chain loses nothing: within 3 stated standard uncertainties (a fixed seed; a
    // Gaussian error passes this with 99.7 % probability, so a failure means a real bias).
    EXPECT_NEAR(r.cs, cs_expected, 3 * r.u_cs);
    EXPECT_NEAR(r.cm, cm_expected, 3 * r.u_cm);
    // ... and the uncertainty is informative: small beside the coefficients it qualifies.
    EXPECT_LT(r.u_cs, 0.05 * std::max(0.05, std::abs(cs_expected)));
    if (r.pitch_deg != 0) {
      EXPECT_GT(std::abs(want.cs_viscous), 5 * r.u_cs);  // the term is visible above the noise
    }
  }

  // The export carries the same numbers, the prediction beside each point.
  const auto rows = session::export_rows(store.database().path(), out.id);
  ASSERT_EQ(rows.size(), 6u);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    // Traceable: the reduction names the zero reading it subtracted, taken at the same
    // position just before the point (the thesis's .ZRO file of the run).
    const auto red = store.reductions(rows[i].point_id).back();
    ASSERT_TRUE(red.zero_point_id) << "point " << rows[i].point;
    const auto zero = store.point(*red.zero_point_id, false);
    const auto point = store.point(rows[i].point_id, false);
    ASSERT_TRUE(zero && point);
    EXPECT_EQ(zero->kind, db::PointKind::Zero);
    EXPECT_EQ(zero->run_id, out.id);
    EXPECT_LT(zero->sequence, point->sequence);
    EXPECT_EQ(zero->gap_over_d, point->gap_over_d);
    EXPECT_EQ(zero->pitch_rad, point->pitch_rad);
    // The line printed as the point was taken is its first reduction; the export's is the one
    // stored once its position's closing zero reading corrected the drift.
    const auto reductions = store.reductions(rows[i].point_id);
    ASSERT_EQ(reductions.size(), 2u);
    EXPECT_DOUBLE_EQ(reductions.front().cs, reports[i].cs);
    EXPECT_DOUBLE_EQ(rows[i].cs, reductions.back().cs);
    EXPECT_TRUE(reductions.back().is_current);
    ASSERT_TRUE(rows[i].cs_pred);
    EXPECT_DOUBLE_EQ(*rows[i].cs_pred, *reports[i].cs_pred);
  }
}

TEST_F(Chain, AStoppedRunKeepsEveryPointTakenAndSaysSo) {
  auto cal = calibration_script();
  auto run = run_script(
      "speed = 20\ndeflection_fit = \"none\"\n"
      "gap_over_d = [0.3, 0.5, 0.8]\n");
  db::Store store = open_store();
  daq::MockTunnel mock(session::consistent_mock_config(run.header.mock, run.header.rig));
  session::Session({store, mock, &mock}, cal.header, {})
      .calibrate(std::get<session::CalibrationScript>(cal.body));

  std::stop_source stop;
  session::Observer obs;
  obs.point_done = [&](const session::PointReport& r) {
    if (r.index == 2) stop.request_stop();  // Ctrl-C after the second point
  };
  const auto out = session::Session({store, mock, &mock}, run.header, obs, stop.get_token())
                       .measure(std::get<session::RunScript>(run.body));
  EXPECT_FALSE(out.complete);
  EXPECT_EQ(out.points, 2);
  EXPECT_EQ(store.run(out.id)->status, db::RunStatus::Aborted);
  EXPECT_EQ(session::export_rows(store.database().path(), out.id).size(), 2u);
}

TEST_F(Chain, AfterARunTheMockNoLongerUsesItsPredictions) {
  auto run = run_script(
      "speed = 20\ndeflection_fit = \"none\"\n"
      "gap_over_d = [0.3]\n");
  db::Store store = open_store();
  daq::MockTunnel mock(session::consistent_mock_config(run.header.mock, run.header.rig));
  calibrate_and_measure(store, run, nullptr, &mock);
  // The run's prediction table is gone with the run: a live point afterwards (the GUI's
  // "Take point") must see no model load rather than read freed memory.
  auto state = mock.state();
  state.running = true;
  state.speed_mps = 6.0;  // the run left the tunnel stopped
  // The rig's own effects (shaft pressure, window deflection) act along the shaft, through the
  // balance centre: any moment at the centre would be the model's.
  EXPECT_EQ(mock.balance_load(state).tail<3>().norm(), 0.0);
}

TEST_F(Chain, ARunUsesACalibrationFileStoredOnceAndRefusesATamperedOne) {
  // Calibrated into one notebook and written to a file (`calibrate --out`, or `out =` here)...
  auto cal = script("[session]\nkind = \"calibration\"\n" + session::testing::rig_toml() +
                    "[calibration]\nschedule = \"" + TL_SOURCE_DIR +
                    "/examples/calibration/table-5.2.toml\"\nout = \"cal.json\"\n");
  {
    db::OpenOptions opts;
    opts.mode = db::OpenMode::CreateOrOpen;
    db::Store first(dir / "first.db", opts);
    daq::MockTunnel mock(session::consistent_mock_config(cal.header.mock, cal.header.rig));
    session::Session({first, mock, &mock}, cal.header, {})
        .calibrate(std::get<session::CalibrationScript>(cal.body));
  }
  ASSERT_TRUE(std::filesystem::exists(dir / "cal.json"));

  // ... then used by runs recorded into another notebook.
  auto run = run_script(
      "calibration = \"cal.json\"\ndeflection_fit = \"none\"\nspeed = 20\ngap_over_d = [0.3]\n");
  db::Store store = open_store();
  daq::MockTunnel mock(session::consistent_mock_config(run.header.mock, run.header.rig));
  const auto& plan = std::get<session::RunScript>(run.body);
  ASSERT_EQ(plan.calibration.kind, session::StoredRef::Kind::File);
  const auto a = session::Session({store, mock, &mock}, run.header, {}).measure(plan);
  const auto b = session::Session({store, mock, &mock}, run.header, {}).measure(plan);
  ASSERT_TRUE(a.complete && b.complete);
  ASSERT_EQ(store.calibrations().size(), 1u) << "the same file must be stored once";
  EXPECT_EQ(store.run(a.id)->calibration_id, store.calibrations()[0].id);
  EXPECT_EQ(store.run(b.id)->calibration_id, store.calibrations()[0].id);

  // A file edited by hand (one digit of C) fails its checksum: refused, nothing stored.
  std::string text = tl::read_file(dir / "cal.json");
  const auto at = text.find_first_of("123456789", text.find("\"C\""));
  ASSERT_NE(at, std::string::npos);
  text[at] = text[at] == '9' ? '8' : static_cast<char>(text[at] + 1);
  std::ofstream(dir / "cal.json") << text;
  const auto runs_before = store.runs().size();
  EXPECT_THROW(session::Session({store, mock, &mock}, run.header, {}).measure(plan),
               tl::InputError);
  EXPECT_EQ(store.runs().size(), runs_before);
  EXPECT_EQ(store.calibrations().size(), 1u);
}

TEST_F(Chain, APointPlacedByTheModelsHeightIsAtTheGapThatHeightGives) {
  session::Predictor predictor(model::load_vehicle((dir / "vehicle.toml").string()));
  // Heights that should give gap/D 0.3 level and 0.5 at +10° (the rig sets the height, the
  // thesis plots gap/D): the wall height for a gap is known independently from the outline.
  const double h0 = predictor.wall_height(0.3, 0.0);
  const double h10 = predictor.wall_height(0.5, 10 * M_PI / 180);
  auto run = run_script(
      "deflection_fit = \"none\"\nspeed = 20\nprediction_curve = 0\n"
      "[[run.point]]\nheight_m = " +
      std::to_string(h0) + "\n[[run.point]]\nheight_in = " + std::to_string(h10 / 0.0254) +
      "\npitch_deg = 10\n");
  db::Store store = open_store();
  daq::MockTunnel mock(session::consistent_mock_config(run.header.mock, run.header.rig));
  const auto out = calibrate_and_measure(store, run, nullptr, &mock);
  ASSERT_TRUE(out.complete);
  const auto rows = session::export_rows(store.database().path(), out.id);
  ASSERT_EQ(rows.size(), 2u);
  // std::to_string keeps 6 decimals: 1e-6 m of height is 1e-5 of D = 0.1 m.
  EXPECT_NEAR(rows[0].gap_over_d, 0.3, 2e-5);
  EXPECT_NEAR(rows[1].gap_over_d, 0.5, 2e-5);
  EXPECT_NEAR(store.point(rows[0].point_id, false)->height_m, h0, 1e-6);

  // A height that puts the body into the wall is refused with its line, before anything runs.
  auto bad = run_script("speed = 20\n[[run.point]]\nheight_m = 0.01\n");
  const auto runs_before = store.runs().size();
  try {
    session::Session({store, mock, &mock}, bad.header, {})
        .measure(std::get<session::RunScript>(bad.body));
    ADD_FAILURE() << "a height inside the wall was accepted";
  } catch (const tl::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("s.toml:7: run.point: height 0.0100 m"), std::string::npos)
        << e.what();
  }
  EXPECT_EQ(store.runs().size(), runs_before);
  EXPECT_THROW(run_script("speed = 20\n[[run.point]]\nheight_m = 0.1\ngap_over_d = 0.3\n"),
               tl::InputError);
}
