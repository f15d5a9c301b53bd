// Groups a run's points by pitch angle and speed into Cs and Cm figures with their predictions.
#include "ui/figures/run_figures.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "common/error.hpp"
#include "common/number_format.hpp"
#include "ui/figures/coefficient_words.hpp"

namespace tl::ui {
namespace {

// The pitch as set on the rig: rounded to the tolerance's resolution, -0 made 0.
double setting(double pitch_deg) {
  const double r = std::round(pitch_deg * 10.0) / 10.0;
  return r == 0.0 ? 0.0 : r;
}

bool same_pitch(double a, double b) { return std::abs(a - b) < kPitchToleranceDeg; }

}  // namespace

std::string pitch_stem(double pitch_deg) {
  const double p = setting(pitch_deg);
  if (p == 0.0) return "pitch0";
  std::string stem = p > 0 ? "pitch+" : "pitch";  // the minus comes with the number
  stem += format_significant(p);
  return stem;
}

std::string pitch_caption(double pitch_deg) {
  const double p = setting(pitch_deg);
  if (p == 0.0) return "pitch 0°";
  // U+2212 minus sign: a typeset figure, not a hyphen. (Appending, not "+" + s: GCC 12 warns
  // falsely about the concatenation of a literal and a temporary, -Wrestrict.)
  std::string caption = "pitch ";
  caption += p > 0 ? "+" : "\u2212";
  caption += format_significant(std::abs(p));
  caption += p > 0 ? "° (bow away from wall)" : "° (bow towards wall)";
  return caption;
}

std::string run_name(const RunFigureInput& input) {
  std::string name = input.run_id > 0 ? "run " + std::to_string(input.run_id) : "run in progress";
  if (input.run_id > 0 && input.state == RunState::Open) name += " (open: incomplete)";
  if (input.state == RunState::Stopped) name += " (stopped: incomplete)";
  return name;
}

std::vector<RunFigure> run_figures(const RunFigureInput& input) {
  if (input.points.empty())
    throw InputError("", 0, "run " + std::to_string(input.run_id),
                     "has no reduced measurement points to plot");

  // Pitch settings in ascending order; points join the first setting within the tolerance.
  std::vector<double> pitches;
  for (const auto& p : input.points)
    if (std::none_of(pitches.begin(), pitches.end(),
                     [&](double q) { return same_pitch(q, setting(p.pitch_deg)); }))
      pitches.push_back(setting(p.pitch_deg));
  std::sort(pitches.begin(), pitches.end());

  std::string note = run_name(input);
  if (!input.vehicle.empty()) note += " · " + input.vehicle;
  if (!input.date.empty()) note += " · " + input.date;
  if (input.simulated) note += " · simulated data (mock tunnel)";

  std::vector<RunFigure> figures;
  for (const Coefficient c : {Coefficient::Cs, Coefficient::Cm}) {
    for (const double pitch : pitches) {
      std::vector<RunPoint> here;
      for (const auto& p : input.points)
        if (same_pitch(setting(p.pitch_deg), pitch)) here.push_back(p);

      // One series per speed (to 0.1 m/s): the thesis's offset grew with U², so speeds must
      // stay apart. A single speed gets the plain label.
      std::map<long, std::vector<RunPoint>> by_speed;
      for (const auto& p : here) by_speed[std::lround(p.speed_mps * 10.0)].push_back(p);

      RunFigure rf;
      rf.coefficient = c;
      rf.pitch_deg = pitch;
      rf.stem = std::string(c == Coefficient::Cs ? "cs_" : "cm_") + pitch_stem(pitch);
      CoefficientFigure& f = rf.figure;
      f.coverage_factor = input.coverage_factor;
      f.title = coefficient_name(c) + " vs. gap/D\n" + pitch_caption(pitch);
      if (input.state != RunState::Complete) f.title += ", " + run_name(input);
      f.x_label = kGapAxis;
      f.y_label = coefficient_axis(c);
      f.note = c == Coefficient::Cs ? note : note + " · Cm > 0: bow away from wall";
      MeasuredSeries clipped;
      clipped.label = kClippedLegend;
      clipped.hollow = true;
      for (const auto& [speed10, pts] : by_speed) {
        MeasuredSeries s;
        s.label = "measured, run " + std::to_string(input.run_id);
        if (by_speed.size() > 1)
          s.label +=
              ", U = " + format_significant(input.speed_unit.from_si(pts.front().speed_mps), 3) +
              " " + input.speed_unit.name;
        for (const auto& p : pts) {
          const MeasuredPoint m = c == Coefficient::Cs ? MeasuredPoint{p.gap_over_d, p.cs, p.u_cs}
                                                       : MeasuredPoint{p.gap_over_d, p.cm, p.u_cm};
          if (p.clipped)
            clipped.points.push_back({m.x, m.y, 0.0});  // its uncertainty is unknown: no bar
          else
            s.points.push_back(m);
        }
        if (!s.points.empty()) f.measured.push_back(std::move(s));
      }
      if (!clipped.points.empty()) {
        clipped.colour = static_cast<int>(f.measured.size());
        f.measured.push_back(std::move(clipped));
      }
      PredictedSeries pred;
      pred.label = input.prediction_label;
      for (const auto& q : input.predictions)
        if (same_pitch(setting(q.pitch_deg), pitch))
          pred.points.push_back(c == Coefficient::Cs ? CurvePoint{q.gap_over_d, q.cs, q.cs_error}
                                                     : CurvePoint{q.gap_over_d, q.cm, q.cm_error});
      rf.has_prediction = !pred.points.empty();
      if (rf.has_prediction) {
        // The colour after the measured series': vermillion beside a single blue series.
        pred.colour = static_cast<int>(f.measured.size());
        f.predicted.push_back(std::move(pred));
      }
      figures.push_back(std::move(rf));
    }
  }
  return figures;
}

CoefficientFigure run_overview(const RunFigureInput& input, Coefficient coefficient) {
  CoefficientFigure f;
  f.coverage_factor = input.coverage_factor;
  f.title = coefficient_name(coefficient) + " vs. gap/D, " + run_name(input);
  f.y_label = coefficient_axis(coefficient);
  if (input.simulated) f.note = "simulated data (mock tunnel)";
  if (input.points.empty()) return f;
  // Per pitch, the same grouping and captions as the per-pitch figures.
  int colour = 0;
  for (const auto& rf : run_figures(input)) {
    if (rf.coefficient != coefficient) continue;
    const std::string caption = pitch_caption(rf.pitch_deg);
    const std::string pitch = caption.substr(0, caption.find(" ("));
    for (auto s : rf.figure.measured) {
      if (s.hollow)
        s.label = pitch + ", " + kClippedLegend;
      else
        s.label = pitch + (rf.figure.measured.size() > 1 && s.label.rfind(',') != std::string::npos
                               ? s.label.substr(s.label.rfind(','))
                               : "");
      s.colour = colour;
      f.measured.push_back(std::move(s));
    }
    for (auto s : rf.figure.predicted) {
      s.label = "BIEM, " + pitch;
      s.colour = colour;
      f.predicted.push_back(std::move(s));
    }
    ++colour;
  }
  return f;
}

}  // namespace tl::ui
