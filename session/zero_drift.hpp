// The drift of a zero reading, measured by the closing zero reading of a tare or a model position:
// per load cell in volts, as loads through C, as a fraction of the signal, and when to warn.
#pragma once

#include "common/units.hpp"

#include <optional>
#include <string>
#include <vector>

#include "calibration/corrections.hpp"
#include "common/load.hpp"
#include "db/records.hpp"

namespace tl::session {

// The drift between the opening and the closing zero reading of the points between them.
// The signal of a load cell is the largest |reading − opening zero| it carried in those points:
// a drift matters beside what is measured with it, and a tare's signal (the Z-force error of a
// few newtons) is a few per cent of the calibrated range, where a drift that fits as a slope in
// U would pass unseen (docs/sessions.md, "The closing zero reading").
struct ZeroDrift {
  Load6 volts = Load6::Zero();    // closing − opening, per load cell
  Load6 u_volts = Load6::Zero();  // its standard uncertainty, from the two readings' σ/√n_eff
  Load6 signal_volts = Load6::Zero();
  std::optional<Load6> loads;  // C·volts: the drift on the balance's axes, N and N·m
  double seconds = 0.0;        // from the opening to the closing reading
  double warn_fraction = 0.0;  // of the signal, above which the drift is warned of

  // |drift| / signal of cell k (infinite for a cell that carried nothing).
  double fraction(int k) const;
  // Warned of: beyond warn_fraction of its signal and resolved, more than three times its
  // standard uncertainty (zero_drift.cpp says why three: six cells at every position).
  bool warned(int k) const;
  bool any_warned() const;
};

ZeroDrift zero_drift(const calibration::ZeroReading& opening,
                     const calibration::ZeroReading& closing, double seconds,
                     const std::vector<Load6>& readings, const Matrix6* C, double warn_fraction);

// For the operator: "zero drift over 41.0 s (closing − opening zero reading): l1 … V; …; largest
// beside its signal: l4, 3.2 % of 0.0066 V".
std::string drift_text(const ZeroDrift& drift, const units::LabUnits& lab);
// The warning, naming the cells and the threshold; empty when none is warned of.
std::string drift_warning(const ZeroDrift& drift);

// The stored zero readings of a run, paired: each opening zero with the points it is subtracted
// from and the closing zero that closes it, if one was taken.
struct ZeroPair {
  db::PointRecord opening;
  std::optional<db::PointRecord> closing;
  std::vector<db::PointRecord> points;  // the readings between (tare, measurement, case)
};
std::vector<ZeroPair> zero_pairs(const std::vector<db::PointRecord>& run_points);

// The drift of a pair whose closing reading exists, from the stored means (σ/√n_eff from the raw
// scans when they were read, else σ/√N); nothing without a closing reading.
std::optional<ZeroDrift> stored_drift(const ZeroPair& pair, const Matrix6* C,
                                      double warn_fraction);

// One line per zero reading of a stored run for a person (`db points`): its drift, or that it has
// no closing reading ("zero reading 3 has no closing zero reading: ..."). Zero readings are
// numbered among the run's zero readings, as `db points` numbers them.
std::vector<std::string> drift_lines(const std::vector<db::PointRecord>& run_points,
                                     const Matrix6* C, const units::LabUnits& lab);

}  // namespace tl::session
