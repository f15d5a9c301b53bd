// A run's points become one Cs and one Cm figure per pitch angle, with the matching predictions.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "common/error.hpp"
#include "ui/figures/coefficient_words.hpp"
#include "ui/figures/run_figures.hpp"

namespace tl::ui {
namespace {

RunFigureInput three_pitches() {
  RunFigureInput in;
  in.run_id = 7;
  in.vehicle = "CSDL";
  in.simulated = true;
  int seq = 0;
  for (double pitch : {0.0, 10.0, -10.0})
    for (double gap : {0.2, 0.5, 1.0})
      in.points.push_back(
          {++seq, pitch + 1e-12, gap, 4.0, 0.1 * gap + pitch, 0.01, -0.01 * gap - pitch, 0.001});
  for (double pitch : {0.0, 10.0})  // no prediction at -10°
    for (double gap : {0.2, 0.5, 1.0}) in.predictions.push_back({pitch, gap, 0.11 * gap, -0.02});
  return in;
}

TEST(RunFigures, MakeACsAndACmFigurePerPitchNamedByPitch) {
  const auto figs = run_figures(three_pitches());
  ASSERT_EQ(figs.size(), 6u);
  std::set<std::string> stems;
  for (const auto& f : figs) stems.insert(f.stem);
  EXPECT_EQ(stems, (std::set<std::string>{"cs_pitch-10", "cs_pitch0", "cs_pitch+10", "cm_pitch-10",
                                          "cm_pitch0", "cm_pitch+10"}));
  EXPECT_EQ(figs[0].stem, "cs_pitch-10");  // ascending pitch, Cs first
}

TEST(RunFigures, PutEachPointInTheFigureOfItsPitchWithItsOwnUncertainty) {
  for (const auto& f : run_figures(three_pitches())) {
    ASSERT_EQ(f.figure.measured.size(), 1u);
    const auto& pts = f.figure.measured[0].points;
    ASSERT_EQ(pts.size(), 3u);
    for (const auto& p : pts) {
      // The fixture's coefficients encode the pitch: Cs = 0.1 gap + pitch, Cm = −0.01 gap − pitch.
      if (f.coefficient == Coefficient::Cs) {
        EXPECT_NEAR(p.y, 0.1 * p.x + f.pitch_deg, 1e-9);
        EXPECT_EQ(p.u, 0.01);
      } else {
        EXPECT_NEAR(p.y, -0.01 * p.x - f.pitch_deg, 1e-9);
        EXPECT_EQ(p.u, 0.001);
      }
    }
  }
}

TEST(RunFigures, AttachThePredictionOfThePitchAndSayWhenThereIsNone) {
  for (const auto& f : run_figures(three_pitches())) {
    if (f.pitch_deg == -10.0) {
      EXPECT_FALSE(f.has_prediction);
      EXPECT_TRUE(f.figure.predicted.empty());
    } else {
      ASSERT_TRUE(f.has_prediction) << f.stem;
      ASSERT_EQ(f.figure.predicted[0].points.size(), 3u);
      const double want = f.coefficient == Coefficient::Cs ? 0.11 * 0.5 : -0.02;
      EXPECT_NEAR(f.figure.predicted[0].points[1].y, want, 1e-12);
    }
  }
}

TEST(RunFigures, CarryEachPredictionsErrorIntoItsCurveAndLeaveAMissingOneMissing) {
  RunFigureInput in = three_pitches();
  in.predictions[1].cs_error = 0.004;  // pitch 0, gap/D 0.5
  in.predictions[1].cm_error = 0.0007;
  for (const auto& f : run_figures(in)) {
    if (f.pitch_deg != 0.0) continue;
    const auto& pts = f.figure.predicted.at(0).points;
    ASSERT_EQ(pts.size(), 3u);
    EXPECT_EQ(pts[1].error, f.coefficient == Coefficient::Cs ? 0.004 : 0.0007);
    EXPECT_TRUE(std::isnan(pts[0].error));  // stored without an error: no band there
    const auto band = prediction_band(f.figure.predicted[0]);
    ASSERT_EQ(band.size(), 1u);
    EXPECT_NEAR(band[0].hi - band[0].lo, 2 * pts[1].error, 1e-15);
  }
}

TEST(RunFigures, SeparateSpeedsIntoSeries) {
  RunFigureInput in;
  in.run_id = 1;
  in.points = {{1, 0.0, 0.3, 3.0, 0.5, 0.01, 0, 0},
               {2, 0.0, 0.3, 6.0, 0.4, 0.01, 0, 0},
               {3, 0.0, 0.6, 6.04, 0.3, 0.01, 0, 0}};
  const auto figs = run_figures(in);
  ASSERT_EQ(figs[0].figure.measured.size(), 2u);
  // The label is in the lab's unit: 3 m/s is 9.84 ft/s by default (3/0.3048 = 9.8425).
  EXPECT_EQ(figs[0].figure.measured[0].label, "measured, run 1, U = 9.84 ft/s");
  EXPECT_EQ(figs[0].figure.measured[1].points.size(), 2u);  // 6.0 and 6.04 are one setting
  in.speed_unit = *units::find_unit(units::Quantity::Speed, "m/s");
  EXPECT_EQ(run_figures(in)[0].figure.measured[0].label, "measured, run 1, U = 3 m/s");
}

TEST(RunFigures, TitleLikeTheThesisAndMarkSimulatedData) {
  const auto figs = run_figures(three_pitches());
  EXPECT_EQ(figs[2].figure.title,
            "Suction force coefficient vs. gap/D\npitch +10° (bow away from wall)");
  EXPECT_EQ(figs[3].figure.title,
            "Pitch moment coefficient vs. gap/D\npitch \u221210° (bow towards wall)");
  EXPECT_NE(figs[0].figure.note.find("simulated data (mock tunnel)"), std::string::npos);
  EXPECT_NE(figs[0].figure.y_label.find("½ρU²S"), std::string::npos);
}

TEST(RunFigures, RefuseARunWithoutPoints) {
  RunFigureInput in;
  in.run_id = 4;
  try {
    run_figures(in);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("run 4"), std::string::npos);
  }
}

// A clipped point is not data: it leaves the measured series for a hollow one, without an error
// bar, whose legend says why; it is not drawn as a normal point with a tiny bar.
TEST(RunFigures, DrawClippedPointsApartAndHollowWithTheirOwnLegend) {
  RunFigureInput in = three_pitches();
  for (auto& p : in.points)
    if (p.pitch_deg < 1 && p.pitch_deg > -1 && p.gap_over_d < 0.3) {
      p.clipped = true;
      p.u_cs = p.u_cm = std::nan("");  // as stored: unknown
    }
  for (const auto& f : run_figures(in)) {
    if (f.pitch_deg != 0.0) {
      ASSERT_EQ(f.figure.measured.size(), 1u);
      continue;
    }
    ASSERT_EQ(f.figure.measured.size(), 2u);
    const auto& normal = f.figure.measured[0];
    const auto& clipped = f.figure.measured[1];
    EXPECT_FALSE(normal.hollow);
    EXPECT_EQ(normal.points.size(), 2u);
    for (const auto& p : normal.points) EXPECT_GT(p.x, 0.3);
    EXPECT_TRUE(clipped.hollow);
    ASSERT_EQ(clipped.points.size(), 1u);
    EXPECT_EQ(clipped.points[0].x, 0.2);
    EXPECT_EQ(clipped.points[0].u, 0.0);  // no bar
    EXPECT_EQ(measured_legend(f.figure, clipped), "clipped (load cell out of range)");
    EXPECT_NO_THROW(validate(f.figure));
  }
}

TEST(RunOverview, DrawsEveryPitchWithItsPredictionInOneColour) {
  const auto f = run_overview(three_pitches(), Coefficient::Cs);
  ASSERT_EQ(f.measured.size(), 3u);
  ASSERT_EQ(f.predicted.size(), 2u);  // no prediction at −10°
  EXPECT_EQ(f.measured[0].label, "pitch −10°");
  EXPECT_EQ(f.measured[1].label, "pitch 0°");
  EXPECT_EQ(f.predicted[0].label, "BIEM, pitch 0°");
  EXPECT_EQ(f.predicted[0].colour, f.measured[1].colour);
  EXPECT_EQ(f.predicted[1].colour, f.measured[2].colour);
  EXPECT_NE(f.measured[0].colour, f.measured[1].colour);
}

TEST(PitchStem, IsFileNameSafeAndSigned) {
  EXPECT_EQ(pitch_stem(10.0), "pitch+10");
  EXPECT_EQ(pitch_stem(-2.5), "pitch-2.5");
  EXPECT_EQ(pitch_stem(-1e-9), "pitch0");
  EXPECT_EQ(pitch_stem(9.99999999), "pitch+10");
}

}  // namespace
}  // namespace tl::ui

namespace tl::ui {
namespace {

TEST(RunFigures, MarkAnIncompleteRunOnEveryFigure) {
  RunFigureInput in = three_pitches();
  in.state = RunState::Open;
  for (const auto& f : run_figures(in)) {
    EXPECT_NE(f.figure.title.find("run 7 (open: incomplete)"), std::string::npos) << f.figure.title;
    EXPECT_EQ(f.figure.note.rfind("run 7 (open: incomplete)", 0), 0u) << f.figure.note;
  }
  for (Coefficient c : {Coefficient::Cs, Coefficient::Cm})
    EXPECT_NE(run_overview(in, c).title.find("(open: incomplete)"), std::string::npos);
  in.state = RunState::Stopped;
  EXPECT_NE(run_figures(in)[0].figure.title.find("run 7 (stopped: incomplete)"), std::string::npos);
  // A complete run's title names no state, and its note names the run plainly.
  in.state = RunState::Complete;
  const auto figs = run_figures(in);
  EXPECT_EQ(figs[0].figure.title.find("incomplete"), std::string::npos);
  EXPECT_EQ(figs[0].figure.note.rfind("run 7 · CSDL", 0), 0u) << figs[0].figure.note;
  // The window's run in progress has no id yet.
  RunFigureInput live;
  live.state = RunState::Open;
  EXPECT_EQ(run_name(live), "run in progress");
}

TEST(RunFigures, TitleTheAxesInWordsWithoutTexSubscripts) {
  // Qwt draws plain text: "F_towards wall" showed its underscore.
  for (const auto& f : run_figures(three_pitches())) {
    EXPECT_EQ(f.figure.y_label.find('_'), std::string::npos) << f.figure.y_label;
    EXPECT_EQ(f.figure.y_label, coefficient_axis(f.coefficient));
  }
  EXPECT_EQ(coefficient_axis(Coefficient::Cs), "Cs = (force towards the wall) / (½ρU²S)");
}

}  // namespace
}  // namespace tl::ui
