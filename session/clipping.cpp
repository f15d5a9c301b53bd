// The clipped points of a run and the operator's explanation when most of them clip.
#include "session/clipping.hpp"

#include <algorithm>
#include <cmath>

#include "common/number_format.hpp"

namespace tl::session {
namespace {

// A load to three significant digits, but never in exponent form ("12000", not "1.2e+04").
std::string load_text(double v) {
  return std::abs(v) >= 1000 ? format_fixed(v, 0) : format_significant(v, 3);
}

}  // namespace

void ClipWatch::add(const daq::Point& point) {
  ++points_;
  if (point.out_of_range() > 0) ++clipped_;
  if (clipped_samples_.size() < point.stats.size()) {
    clipped_samples_.resize(point.stats.size(), 0);
    samples_.resize(point.stats.size(), 0);
  }
  for (std::size_t k = 0; k < point.stats.size(); ++k) {
    clipped_samples_[k] += point.stats[k].out_of_range;
    samples_[k] += point.stats[k].count;
  }
}

std::string ClipWatch::channels_text() const {
  std::string text;
  for (std::size_t k = 0; k < clipped_samples_.size(); ++k) {
    if (clipped_samples_[k] == 0) continue;
    text.append(text.empty() ? "" : ", ");
    text.append("load cell " + std::to_string(k + 1) + ": " +
                std::to_string(clipped_samples_[k]) + " of " + std::to_string(samples_[k]) +
                " samples");
  }
  return text;
}

std::string clipping_stop_reason(const ClipWatch& watch, const ClipContext& c) {
  static const char* const kNames[6] = {"Fx", "Fy", "Fz", "Mx", "My", "Mz"};
  std::string text = std::to_string(watch.clipped()) + " of the first " +
                     std::to_string(watch.points()) +
                     " points clipped: their load cells were out of range (" +
                     watch.channels_text() + " at an end of the converter's scale)";
  // The component the prediction loads most beyond the calibrated range says why.
  int worst = -1;
  double worst_ratio = 0.0;
  for (int i = 0; i < 6; ++i) {
    if (!(c.calibrated(i) > 0)) continue;
    const double ratio = std::abs(c.predicted(i)) / c.calibrated(i);
    if (ratio > worst_ratio) worst = i, worst_ratio = ratio;
  }
  if (worst >= 0) {
    const units::Unit& u = c.units.load_component(worst);
    auto load = [&u](double si) { return load_text(u.from_si(si)) + " " + u.name; };
    text.append(". The balance was calibrated up to |" + std::string(kNames[worst]) + "| " +
                load(c.calibrated(worst)) + "; the prediction puts " + load(c.predicted(worst)) +
                " on it at this speed (" + load_text(worst_ratio) + " times that)");
  }
  const units::Unit& l = c.units.length;
  auto length = [&l](double m) { return format_significant(l.from_si(m), 3) + " " + l.name; };
  text.append(". The model (" + c.vehicle + ", " + length(c.length_m) + " long, " +
              length(c.diameter_m) +
              " across) is too large for this rig's balance at this speed: use a model of the "
              "rig's size (e.g. a scale model), a lower speed, or a balance for these loads. The "
              "points taken are stored, marked clipped, without uncertainty");
  return text;
}

}  // namespace tl::session
