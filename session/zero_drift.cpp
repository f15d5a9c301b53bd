// The zero drift a closing zero reading measures, its words for the operator, and the stored
// zero readings of a run paired.
#include "session/zero_drift.hpp"

#include <cmath>
#include <limits>
#include <map>

#include "common/number_format.hpp"
#include "common/rig_defaults.hpp"
#include "db/reprocess.hpp"
#include "db/utc_time.hpp"

namespace tl::session {
namespace {

std::string cell_name(int k) { return std::string(kCellNames[static_cast<std::size_t>(k)]); }

std::string signed_number(double v) {
  std::string text(v >= 0 ? "+" : "");
  return text.append(format_significant(v, 2));
}

std::string volts_text(double v) { return signed_number(v).append(" V"); }

// A drift in load units: the lab's force unit for Fx..Fz, its moment unit for Mx..Mz.
std::string load_text(double si, int k, const units::LabUnits& lab) {
  const units::Unit& unit = k < 3 ? lab.force : lab.moment;
  return signed_number(unit.from_si(si)).append(" ").append(unit.name);
}

// Two significant digits, never an exponent (a cell that carried almost nothing: "1300 %").
std::string percent(double fraction) {
  if (!std::isfinite(fraction)) return "all";
  const double p = 100.0 * fraction;
  return (p >= 10.0 ? format_fixed(p, 0) : format_significant(p, 2)).append(" %");
}

// The cell whose drift is largest beside its signal.
int worst_cell(const ZeroDrift& d) {
  int worst = 0;
  for (int k = 1; k < 6; ++k)
    if (d.fraction(k) > d.fraction(worst)) worst = k;
  return worst;
}

calibration::ZeroReading reading_of(const db::PointRecord& p) {
  calibration::ZeroReading z;
  for (int k = 0; k < 6 && k < static_cast<int>(p.mean_v.size()); ++k) z.volts(k) = p.mean_v[k];
  if (!p.raw.counts.empty()) {
    const auto stats = db::channel_statistics(p.raw);
    for (int k = 0; k < 6 && k < static_cast<int>(stats.sem_v.size()); ++k) z.sem(k) = stats.sem_v[k];
  } else if (p.raw.scans > 0) {
    for (int k = 0; k < 6 && k < static_cast<int>(p.std_v.size()); ++k)
      z.sem(k) = p.std_v[k] / std::sqrt(static_cast<double>(p.raw.scans));
  }
  return z;
}

}  // namespace

double ZeroDrift::fraction(int k) const {
  if (!(signal_volts(k) > 0)) return std::numeric_limits<double>::infinity();
  return std::abs(volts(k)) / signal_volts(k);
}

// Three standard uncertainties, not two: six cells are tested at every position, and at 2u a
// balance that does not drift at all is warned of by its noise alone at about a quarter of the
// positions (1 − 0.954⁶; the demo's mock drifts 20 µV in 10 s, beside a difference whose u is
// about 160 µV, σ 2.5 mV over 500 scans in each reading, and it warned at 3 of the run's 21
// positions). At 3u that is 1.6 % of the positions.
bool ZeroDrift::warned(int k) const {
  return fraction(k) > warn_fraction && std::abs(volts(k)) > 3.0 * u_volts(k);
}

bool ZeroDrift::any_warned() const {
  for (int k = 0; k < 6; ++k)
    if (warned(k)) return true;
  return false;
}

ZeroDrift zero_drift(const calibration::ZeroReading& opening,
                     const calibration::ZeroReading& closing, double seconds,
                     const std::vector<Load6>& readings, const Matrix6* C, double warn_fraction) {
  ZeroDrift d;
  d.volts = closing.volts - opening.volts;
  for (int k = 0; k < 6; ++k) d.u_volts(k) = std::hypot(opening.sem(k), closing.sem(k));
  for (const Load6& r : readings)
    d.signal_volts = d.signal_volts.cwiseMax((r - opening.volts).cwiseAbs());
  if (C) d.loads = *C * d.volts;
  d.seconds = seconds;
  d.warn_fraction = warn_fraction;
  return d;
}

std::string drift_text(const ZeroDrift& d, const units::LabUnits& lab) {
  std::string text = "zero drift over " + format_fixed(d.seconds, 1) +
                     " s (closing − opening zero reading):";
  for (int k = 0; k < 6; ++k) {
    text.append(k ? ", " : " ");
    text.append(cell_name(k)).append(" ").append(volts_text(d.volts(k)));
  }
  if (d.loads) {
    text.append("; through C");
    for (int k = 0; k < 6; ++k) {
      text.append(k ? ", " : " ");
      text.append(kLoadNames[static_cast<std::size_t>(k)]).append(" ");
      text.append(load_text((*d.loads)(k), k, lab));
    }
  }
  const int w = worst_cell(d);
  text.append("; largest beside its signal: ").append(cell_name(w)).append(", ");
  text.append(percent(d.fraction(w))).append(" of ").append(format_significant(d.signal_volts(w), 2));
  text.append(" V");
  return text;
}

std::string drift_warning(const ZeroDrift& d) {
  std::string cells;
  for (int k = 0; k < 6; ++k) {
    if (!d.warned(k)) continue;
    cells.append(cells.empty() ? "" : ", ").append(cell_name(k)).append(" (");
    cells.append(percent(d.fraction(k))).append(")");
  }
  if (cells.empty()) return {};
  return "warning: the zero drifted by more than " + percent(d.warn_fraction) +
         " of the signal (rig.zero_drift_warning) on " + cells + " over " +
         format_fixed(d.seconds, 1) +
         " s: the points between are corrected linearly in time between the two zero readings; "
         "a bridge that drifts this much wants a longer warm-up or a zero reading more often";
}

std::vector<ZeroPair> zero_pairs(const std::vector<db::PointRecord>& run_points) {
  std::vector<ZeroPair> pairs;
  std::map<db::Id, std::size_t> by_opening;
  for (const auto& p : run_points) {
    if (p.kind == db::PointKind::Zero && !p.closes_zero_id) {
      by_opening[p.id] = pairs.size();
      pairs.push_back({p, std::nullopt, {}});
    } else if (p.kind == db::PointKind::Zero) {
      if (auto it = by_opening.find(*p.closes_zero_id); it != by_opening.end())
        pairs[it->second].closing = p;  // the last, should there be several
    } else if (!pairs.empty() && p.quality == db::PointQuality::Ok) {
      pairs.back().points.push_back(p);
    }
  }
  return pairs;
}

std::optional<ZeroDrift> stored_drift(const ZeroPair& pair, const Matrix6* C,
                                      double warn_fraction) {
  if (!pair.closing) return std::nullopt;
  std::vector<Load6> readings;
  for (const auto& p : pair.points) readings.push_back(reading_of(p).volts);
  const double seconds = db::seconds_between(pair.opening.acquired_utc, pair.closing->acquired_utc);
  return zero_drift(reading_of(pair.opening), reading_of(*pair.closing),
                    std::isfinite(seconds) ? seconds : 0.0, readings, C, warn_fraction);
}

std::vector<std::string> drift_lines(const std::vector<db::PointRecord>& run_points,
                                     const Matrix6* C, const units::LabUnits& lab) {
  std::vector<std::string> lines;
  for (const ZeroPair& pair : zero_pairs(run_points)) {
    const std::string opening = "zero reading " + std::to_string(pair.opening.number);
    if (auto d = stored_drift(pair, C, rig_defaults::kZeroDriftWarning))
      lines.push_back(opening + ", closed by zero reading " + std::to_string(pair.closing->number) +
                      ": " + drift_text(*d, lab));
    else if (!pair.points.empty())
      lines.push_back(opening + " has no closing zero reading (the run stopped before it, or was "
                                "recorded before there were any): the drift of its " +
                      std::to_string(pair.points.size()) + " point" +
                      (pair.points.size() == 1 ? "" : "s") +
                      " is not measured, only bounded by the rig's zero_drift_v_per_s");
  }
  return lines;
}

}  // namespace tl::session
