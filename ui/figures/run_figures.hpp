// The Cs and Cm figures of one run, one per pitch angle, like the thesis's Figures 5.7–5.20.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "common/units.hpp"
#include "ui/figures/coefficient_figure.hpp"

namespace tl::ui {

// One reduced measurement point, as the figures need it (plain values, no database types).
struct RunPoint {
  int number = 0;  // among the run's measurements (db::PointRecord::number)
  double pitch_deg = 0.0;
  double gap_over_d = 0.0;
  double speed_mps = 0.0;
  double cs = 0.0, u_cs = 0.0;  // standard uncertainties
  double cm = 0.0, u_cm = 0.0;
  bool clipped = false;  // a load cell out of range: drawn hollow, apart, without error bars
};

// The legend entry of a run's clipped points.
inline constexpr const char* kClippedLegend = "clipped (load cell out of range)";

// One stored prediction of the potential-flow code.
struct RunPrediction {
  double pitch_deg = 0.0;
  double gap_over_d = 0.0;
  double cs = 0.0;
  double cm = 0.0;
  // Their discretization errors; NaN = missing (stored without one).
  double cs_error = std::numeric_limits<double>::quiet_NaN();
  double cm_error = std::numeric_limits<double>::quiet_NaN();
};

// Whether the run's points are all there: an open run is still being recorded (or its recorder
// died), a stopped one ended early. Every figure of an incomplete run says so.
enum class RunState { Complete, Open, Stopped };

// Everything the figures of a run say.
struct RunFigureInput {
  long long run_id = 0;  // 0: a run in progress that has no id yet (the window's session)
  RunState state = RunState::Complete;
  std::string vehicle;     // e.g. "CSDL" (in the note)
  std::string date;        // e.g. "2026-12-13" (in the note)
  bool simulated = false;  // the mock tunnel: the note says so plainly
  std::string prediction_label = "potential flow (BIEM)";
  std::vector<RunPoint> points;
  std::vector<RunPrediction> predictions;
  double coverage_factor = 2.0;                      // error bars ±k·u
  units::Unit speed_unit = units::LabUnits{}.speed;  // the lab's: a legend's "U = 20 ft/s"
};

enum class Coefficient { Cs, Cm };

struct RunFigure {
  Coefficient coefficient = Coefficient::Cs;
  double pitch_deg = 0.0;
  std::string stem;  // file name without suffix: "cs_pitch+10", "cm_pitch-10", "cs_pitch0"
  bool has_prediction = false;
  CoefficientFigure figure;
};

// Pitch angles that differ by less than this are the same setting (degrees): the rig sets pitch
// to a tenth of a degree, and angles stored in radians come back with rounding digits.
inline constexpr double kPitchToleranceDeg = 0.05;

// A Cs and a Cm figure per pitch angle (ascending), measurements of each speed as a series,
// the predictions of that pitch as the curve. Throws tl::InputError when the run has no points.
std::vector<RunFigure> run_figures(const RunFigureInput& input);

// One figure with every pitch angle of the run: a series and a prediction line per pitch, in the
// same colour (the GUI's view of the run in progress).
CoefficientFigure run_overview(const RunFigureInput& input, Coefficient coefficient);

// How every figure names the run: "run 3", "run 3 (open: incomplete)", "run 3 (stopped:
// incomplete)", "run in progress" (no id yet).
std::string run_name(const RunFigureInput& input);

// "pitch+10", "pitch-2.5", "pitch0": a file-name-safe pitch label.
std::string pitch_stem(double pitch_deg);
// "pitch +10° (bow away from wall)", "pitch −10° (bow towards wall)", "pitch 0°".
std::string pitch_caption(double pitch_deg);

}  // namespace tl::ui
