// The one place a point's reduction input is put together, for the recorder and reprocessing.
#pragma once

#include <optional>

#include "calibration/reduction.hpp"
#include "common/load.hpp"
#include "session/records.hpp"
#include "session/run_configuration.hpp"

namespace tl::session {

// A channel's mean and its standard error, for the six load cells.
struct CellReading {
  Load6 mean = Load6::Zero();
  Load6 sem = Load6::Zero();
};

// What stays the same for every point of a run.
struct ReductionBasis {
  ReductionSettings settings;
  calibration::Balance balance;
  std::optional<calibration::DeflectionFit> deflection;
  std::optional<TunnelSpeedFit> tunnel;  // the RPM-to-speed line, for points given by RPM
  // The unit of the manometer heights and of their σ: the recorder reduces in the manometer's
  // own unit, as read; the notebook keeps metres, so reprocessing uses 1.
  double manometer_unit_m = 1.0;
  double manometer_sigma = 0.0;  // one reading's standard uncertainty, in that unit
  double area_m2 = 0.0;                  // the vehicle's frontal area S
  double length_m = 0.0;                 // its length L
};

// One point as measured: its reading, the zero reading before it, and where the model was.
struct PointMeasurement {
  CellReading now, zero;
  double h = 0.0, h0 = 0.0;  // manometer heights at speed and at rest, in basis.manometer_unit_m
  double speed_mps = 0.0;
  double rpm = 0.0;  // > 0 when the speed came from the tunnel's RPM line
  double height_m = 0.0, gap_over_d = 0.0, pitch_rad = 0.0;
  double seconds_since_zero = 0.0;  // from the zero reading to this point (its drift)
  // The zero reading that closed this point's zero, and the seconds from the opening reading to
  // it: the zero subtracted is then the line between the two (calibration::zero_between).
  std::optional<CellReading> closing_zero;
  double closing_seconds = 0.0;
};

// The speed's standard uncertainty as the run defines it: through the RPM line for an RPM
// point, relative to the speed for one given directly (run-wide in runs before 2026-12-13).
double speed_sigma(const ReductionBasis& basis, double speed_mps, double rpm);

// The reduction's input; rho is the water density the point is reduced with.
calibration::PointInput point_input(const ReductionBasis& basis, const PointMeasurement& m,
                                    double rho);

}  // namespace tl::session
