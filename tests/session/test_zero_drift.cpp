// The closing zero reading of a tare and of a run's positions: stored and linked, the drift it
// measures (and warns of) against the mock's own drift, the tare's fit and the run's points
// corrected, and a run stopped before it saying so.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>

#include "common/error.hpp"
#include "common/read_file.hpp"
#include "db/utc_time.hpp"
#include "session/export_table.hpp"
#include "session/records.hpp"
#include "session/zero_drift.hpp"
#include "tests/session/session_fixtures.hpp"

using namespace tl;
using ::testing::HasSubstr;
using ::testing::Not;

namespace {

class ZeroDriftSession : public session::testing::SessionFixture {
 protected:
  // The example rig with the mock drifting at `volts_per_s` ([rig.mock] drift_v_per_s) and the
  // warning at `warning` ([rig] zero_drift_warning).
  std::string drifting_rig(double volts_per_s, double warning = 0.01) {
    std::string text = read_file(std::filesystem::path(TL_SOURCE_DIR) / "examples/rig.toml");
    text = std::regex_replace(text, std::regex("\ndrift_v_per_s = [0-9.e-]+"),
                              "\ndrift_v_per_s = " + std::to_string(volts_per_s));
    text = std::regex_replace(text, std::regex("\nzero_drift_warning = [0-9.]+"),
                              "\nzero_drift_warning = " + std::to_string(warning));
    const auto file = dir / ("rig-" + std::to_string(++rigs_) + ".toml");
    std::ofstream(file) << text;
    return "rig = \"" + file.string() + "\"\n";
  }
  session::SessionScript tare_on(const std::string& rig) {
    return script("[session]\nkind = \"tare\"\n" + rig + "[tare]\nspeeds = [4, 8, 12, 16, 20, 24, 28]\n");
  }
  // A calibration on the example rig (its 2 µV/s drift is nothing over 27 cases), so that only
  // the session under test drifts.
  void calibrate(db::Store& store) {
    const auto cal = calibration_script();
    daq::MockTunnel mock(session::consistent_mock_config(cal.header.mock, cal.header.rig));
    session::Session({store, mock, &mock}, cal.header, {})
        .calibrate(std::get<session::CalibrationScript>(cal.body));
  }
  struct Tare {
    session::Outcome outcome;
    std::vector<std::string> said;
  };
  Tare tare(db::Store& store, const session::SessionScript& s) {
    daq::MockTunnel mock(session::consistent_mock_config(s.header.mock, s.header.rig));
    Tare t;
    session::Observer obs;
    obs.message = [&](const std::string& m) { t.said.push_back(m); };
    t.outcome = session::Session({store, mock, &mock}, s.header, obs)
                    .tare(std::get<session::TareScript>(s.body));
    return t;
  }
  static std::string warning_of(const Tare& t) {
    for (const auto& m : t.said)
      if (m.rfind("warning: the zero drifted", 0) == 0) return m;
    return {};
  }
  int rigs_ = 0;
};

TEST_F(ZeroDriftSession, ATareEndsWithAClosingZeroReadingLinkedToItsOpeningOne) {
  db::Store store = open_store();
  calibrate(store);
  const Tare t = tare(store, tare_on(drifting_rig(2e-4)));
  ASSERT_TRUE(t.outcome.complete) << t.outcome.summary;
  const db::Id run = *store.fit(t.outcome.id)->session_run_id;
  const auto points = store.points(run, true);
  ASSERT_EQ(points.size(), 9u);  // opening zero, 7 speeds, closing zero
  const db::PointRecord& opening = points.front();
  const db::PointRecord& closing = points.back();
  EXPECT_EQ(opening.kind, db::PointKind::Zero);
  EXPECT_FALSE(opening.closes_zero_id);
  EXPECT_EQ(closing.kind, db::PointKind::Zero);
  ASSERT_TRUE(closing.closes_zero_id);
  EXPECT_EQ(*closing.closes_zero_id, opening.id);
  EXPECT_EQ(closing.raw.counts.size(), opening.raw.counts.size());  // the same scans, kept

  // The drift is the difference of the two readings, and it is the mock's: 2e-4 V/s over the
  // 40 s of simulated acquisition between them (8 points of 500 scans at 100/s), within four
  // standard errors of the difference.
  const auto pairs = session::zero_pairs(points);
  ASSERT_EQ(pairs.size(), 1u);
  const auto d = session::stored_drift(pairs[0], nullptr, 0.01);
  ASSERT_TRUE(d);
  EXPECT_NEAR(d->seconds, 40.0, 1e-3);
  for (int k = 0; k < 6; ++k) {
    EXPECT_DOUBLE_EQ(d->volts(k), closing.mean_v[k] - opening.mean_v[k]);
    EXPECT_NEAR(d->volts(k), 2e-4 * 40.0, 4 * d->u_volts(k)) << "cell " << k;
  }
  EXPECT_THAT(warning_of(t), HasSubstr("l4 ("));
}

// The case that fooled the fit: a drift linear in time is linear in U along a tare whose speeds
// rise with time, so it lands in b with an excellent rms. Corrected, b is the undrifted tare's.
TEST_F(ZeroDriftSession, TheTaresFitCorrectsTheDriftAndWarnsOfIt) {
  db::Store still_store = open_store();
  calibrate(still_store);
  const Tare still = tare(still_store, tare_on(drifting_rig(0.0)));
  ASSERT_TRUE(still.outcome.complete);
  EXPECT_EQ(warning_of(still), "");  // no drift, no warning
  const auto b_still = session::deflection_from_record(*still_store.fit(still.outcome.id));

  const Tare drifted = tare(still_store, tare_on(drifting_rig(2e-4)));
  ASSERT_TRUE(drifted.outcome.complete);
  const auto b_drift = session::deflection_from_record(*still_store.fit(drifted.outcome.id));
  const double sigma_b = std::sqrt(b_still.covariance(1, 1));
  // Uncorrected, the drift would move b by (C·drift)_z · 5 s per speed / 4 ft/s per speed: the
  // mock's C_true has 30 N/V from each of l4-l6 into Fz (and 2 % cross-talk from the others).
  const Matrix6 C = daq::MockConfig::default_c_true();
  const double shift = C.row(2).sum() * 2e-4 * 5.0 / (4 * 0.3048);
  ASSERT_GT(shift, 5 * sigma_b);  // large enough to see: the test can tell the two apart
  // The same seed's noise, so the fits differ by the drift's effect on quantization alone.
  EXPECT_NEAR(b_drift.b, b_still.b, 2 * sigma_b) << "uncorrected it would be " << b_still.b + shift;
  EXPECT_NEAR(b_drift.a, b_still.a, 2 * std::sqrt(b_still.covariance(0, 0)));
  EXPECT_THAT(warning_of(drifted), HasSubstr("l4 ("));
  EXPECT_THAT(drifted.outcome.summary, HasSubstr("the zero drift is corrected (without it"));
}

// l4 drifts 2e-4 V/s · 40 s = 8 mV beside its largest tare signal of about 0.35 V: about 2.3 %.
TEST_F(ZeroDriftSession, TheWarningComesAboveItsThresholdAndNotBelow) {
  db::Store store = open_store();
  calibrate(store);
  EXPECT_THAT(warning_of(tare(store, tare_on(drifting_rig(2e-4, 0.01)))), HasSubstr("l4 ("));
  const Tare relaxed = tare(store, tare_on(drifting_rig(2e-4, 0.05)));
  EXPECT_THAT(warning_of(relaxed), Not(HasSubstr("l4 (")));
  EXPECT_THROW(tare_on(drifting_rig(2e-4, 1.5)), InputError);  // not a fraction
}

// A run of two positions with two speeds each, on a mock drifting 5e-3 V/s (10 s per point: a
// shift of Cs of several u(Cs)), against the same run without drift.
TEST_F(ZeroDriftSession, ARunsPositionsAreClosedAndTheirPointsCorrected) {
  const std::string points =
      "deflection_fit = \"none\"\n"
      "[[run.point]]\ngap_over_d = 0.3\nspeed = 16\n[[run.point]]\ngap_over_d = 0.3\nspeed = 20\n"
      "[[run.point]]\ngap_over_d = 0.5\nspeed = 16\n[[run.point]]\ngap_over_d = 0.5\nspeed = 20\n";
  auto measure = [&](db::Store& store, double drift) {
    const auto s = script("[session]\nkind = \"run\"\n" + drifting_rig(drift) +
                          "[run]\nvehicle = \"vehicle.toml\"\n" + points);
    daq::MockTunnel mock(session::consistent_mock_config(s.header.mock, s.header.rig));
    return session::Session({store, mock, &mock}, s.header, {})
        .measure(std::get<session::RunScript>(s.body));
  };
  db::Store store = open_store();
  calibrate(store);
  const auto still = measure(store, 0.0);
  const auto drifted = measure(store, 5e-3);
  ASSERT_TRUE(drifted.complete) << drifted.summary;
  EXPECT_THAT(drifted.summary, HasSubstr("zero drift measured at 2 positions and corrected"));

  const auto stored = store.points(drifted.id, false);
  int closing = 0;
  for (const auto& p : stored) closing += p.closes_zero_id.has_value();
  EXPECT_EQ(closing, 2);
  const auto a = store.reduced_points(still.id), b = store.reduced_points(drifted.id);
  ASSERT_EQ(a.size(), b.size());
  int compared = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (b[i].point.kind != db::PointKind::Measurement) continue;
    const auto& corrected = *b[i].reduction;
    const auto first = store.reductions(b[i].point.id);
    ASSERT_EQ(first.size(), 2u);  // as taken, and corrected once its position was closed
    const auto& uncorrected = first.front();
    // The same seed's noise: corrected, the drift is gone to within the quantization's reshuffle
    // (less than one u); uncorrected it is several u away.
    EXPECT_NEAR(corrected.cs, a[i].reduction->cs, corrected.u_cs) << "point " << b[i].point.number;
    EXPECT_GT(std::abs(uncorrected.cs - a[i].reduction->cs), 3 * corrected.u_cs);
    bool line = false;
    for (const auto& l : corrected.budget)
      line = line || (l.source == "zero_drift" && l.description.find("closing") != std::string::npos);
    EXPECT_TRUE(line) << "the budget's zero_drift source is the departure from the line";
    ++compared;
  }
  EXPECT_EQ(compared, 4);

  // The export's sidecar carries each position's drift: the mock's 5e-3 V/s over the seconds
  // between its two readings, within 1 mV (about seven standard errors of the difference).
  std::ostringstream meta;
  session::write_csv_sidecar(session::export_table(store.database().path(), drifted.id),
                             units::LabUnits{}, meta);
  const auto zeros = nlohmann::json::parse(meta.str())["provenance"]["runs"][0]["zero_drift"];
  ASSERT_EQ(zeros.size(), 2u);
  for (const auto& z : zeros) {
    ASSERT_FALSE(z["closing_zero_reading"].is_null());
    for (int k = 0; k < 6; ++k)
      EXPECT_NEAR(z["drift_v"][k].get<double>(), 5e-3 * z["seconds"].get<double>(), 1e-3);
  }
}

TEST_F(ZeroDriftSession, ARunStoppedBeforeItsClosingZeroHasNoneAndSaysSo) {
  db::Store store = open_store();
  calibrate(store);
  const auto s = script("[session]\nkind = \"run\"\n" + drifting_rig(2e-4) +
                        "[run]\nvehicle = \"vehicle.toml\"\ndeflection_fit = \"none\"\n"
                        "speed = 20\ngap_over_d = [0.3]\n[[run.point]]\ngap_over_d = 0.3\n"
                        "speed = 16\n");
  daq::MockTunnel mock(session::consistent_mock_config(s.header.mock, s.header.rig));
  std::stop_source stop;
  session::Observer obs;
  obs.point_done = [&](const session::PointReport& r) {
    if (r.index == 1) stop.request_stop();  // Ctrl-C after the first point
  };
  const auto out = session::Session({store, mock, &mock}, s.header, obs, stop.get_token())
                       .measure(std::get<session::RunScript>(s.body));
  ASSERT_FALSE(out.complete);
  EXPECT_THAT(out.summary, HasSubstr("1 point without a closing zero reading"));
  const auto points = store.points(out.id, false);
  for (const auto& p : points) EXPECT_FALSE(p.closes_zero_id) << "no closing zero is invented";
  const auto lines = session::drift_lines(points, nullptr, units::LabUnits{});
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_THAT(lines[0], HasSubstr("zero reading 1 has no closing zero reading"));
  std::ostringstream meta;
  session::write_csv_sidecar(session::export_table(store.database().path(), out.id),
                             units::LabUnits{}, meta);
  EXPECT_TRUE(nlohmann::json::parse(meta.str())["provenance"]["runs"][0]["zero_drift"][0]
                  ["closing_zero_reading"]
                      .is_null());
  // Its point keeps the bound of the drift from the opening reading alone: rate·Δt/√3.
  const auto reduced = store.reduced_points(out.id);
  const auto& point = reduced.at(1);
  ASSERT_EQ(store.reductions(point.point.id).size(), 1u);
  const double dt = db::seconds_between(points[0].acquired_utc, point.point.acquired_utc);
  bool bounded = false;
  for (const auto& l : point.reduction->budget)
    if (l.source == "zero_drift") {
      bounded = true;
      EXPECT_NEAR(l.u, s.header.rig.uncertainty.zero_drift_v_per_s * dt / std::sqrt(3.0), 1e-12);
    }
  EXPECT_TRUE(bounded);
}

TEST(ZeroDrift, IsWarnedOfOnlyWhenBeyondItsFractionAndThreeTimesItsUncertainty) {
  // One cell, l2: a signal of 10 mV and a 1 % threshold, so any drift above 0.1 mV is beyond
  // the fraction; the readings' scatter gives the difference u = 0.16 mV (σ 2.5 mV over 500
  // scans, twice). At 2.5u, beyond the fraction but within what six cells' noise gives at some
  // position in four, it is not warned of; at 3.5u it is; a resolved drift below the fraction
  // is not either.
  calibration::ZeroReading opening, closing;
  const double sem = 2.5e-3 / std::sqrt(500.0);
  opening.sem = closing.sem = Load6::Constant(sem);
  const double u = std::hypot(sem, sem);
  const std::vector<Load6> readings{Load6::Constant(0.010)};
  auto drift_of = [&](double volts) {
    closing.volts = Load6::Zero();
    closing.volts(1) = volts;
    return session::zero_drift(opening, closing, 10.0, readings, nullptr, 0.01);
  };
  EXPECT_FALSE(drift_of(2.5 * u).warned(1));
  EXPECT_TRUE(drift_of(3.5 * u).warned(1));
  EXPECT_FALSE(drift_of(3.5 * u).warned(0));  // the cells that did not drift
  const std::vector<Load6> strong{Load6::Constant(1.0)};  // 1 V: 3.5u is 0.06 % of it
  closing.volts(1) = 3.5 * u;
  EXPECT_FALSE(session::zero_drift(opening, closing, 10.0, strong, nullptr, 0.01).warned(1));
}

}  // namespace
