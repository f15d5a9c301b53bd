// Corrections of a measured load (§5.10–5.12): zero, mounting-shaft pressure, window deflection.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "common/load.hpp"
#include "common/units.hpp"
#include "common/rig_defaults.hpp"

namespace tl::calibration {

// Zero: the zero-speed reading of the same run (the thesis's .ZRO file) subtracted, in volts,
// before C is applied.
inline Load6 zero_corrected(const Load6& volts, const Load6& zero_volts) {
  return volts - zero_volts;
}

// A zero reading: each load cell's mean and its standard error, V.
struct ZeroReading {
  Load6 volts = Load6::Zero();
  Load6 sem = Load6::Zero();
};

// The zero in force at a point taken between an opening and a closing zero reading (the tunnel
// stopped before and after, the model in the same position). A drift measured by the two is a
// recognised systematic effect, so it is corrected (GUM 3.2.4): the zero is the straight line in
// time between the readings, with the standard error of that line from the two readings'
// scatter. What the line cannot know is how the drift ran between them: a drift whose rate never
// exceeds R departs from the line by at most the bound below, zero at both readings and largest
// half-way. R = |s| + r, s the measured mean rate and r the rig's stated bound of the drift rate,
// read here as how far the rate may stray from its mean: for a still zero (s ≈ 0) it is the
// rig's bound as the uncorrected budget uses it, and a drift faster than the rig file states
// (which the measurement shows) is not taken to have run at exactly its mean rate.
struct ZeroLine {
  Load6 volts = Load6::Zero();
  Load6 sem = Load6::Zero();
  Load6 departure_bound = Load6::Zero();  // half-width, V: rectangular ±bound about the line
  double closing_weight = 0.0;            // (t − t0)/(t1 − t0), clamped to 0..1
};
// t and span in seconds from the opening reading: to the point and to the closing reading
// (span > 0). rate_bound in V/s (≥ 0).
ZeroLine zero_between(const ZeroReading& opening, const ZeroReading& closing, double t, double span,
                      double rate_bound);

// The manometer on the pressure tap in the end of the mounting shaft.
struct Manometer {
  double fluid_density = rig_defaults::kManometerFluidDensity;  // kg/m³ (water by default)
  double height_unit = units::kInch;            // m per unit of h and h0 (inches by default)
  double gravity = units::kGravity;             // m/s²
};

// ΔP = ρ_m g (h − h0), Pa (eq 5.10). h at speed, h0 at rest, in the manometer's unit;
// at speed the pressure falls, so h − h0 < 0 and ΔP < 0.
double shaft_pressure_change(const Manometer& manometer, double h, double h0);

// The spurious load the pressure change puts on the balance, on wall axes at the shaft axis
// (no moment about any point of the axis): ΔP acts on the shaft end of area π r², which faces
// +z into the model's cavity, so the balance sees F_z = −ΔP·π r² (eq 5.9); at speed ΔP < 0 and
// the balance reads a force away from the wall. The correction subtracts it.
Load6 shaft_pressure_load(double delta_p, double shaft_radius);

// The window-deflection tare (§5.12, Figure 5.6): Z-force error y = a U² + b U + c against
// tunnel speed, fitted by least squares (Householder QR) to a tare run with the shaft flush
// with the wall and no model. SI: U in m/s, y in N, on the dynamometer's z axis.
struct DeflectionFit {
  double a = 0.0, b = 0.0, c = 0.0;
  std::vector<double> speeds;  // the tare data the fit came from
  std::vector<double> errors;
  double residual_rms = 0.0;
  int dof = 0;  // points − 3
  // Covariance of (a, b, c): s²(AᵀA)⁻¹, s² = RSS/dof; zero when dof = 0.
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  // The standard uncertainty (N) of a shift common to every tare point — its one zero reading
  // and manometer h0 — which lands in c where the residuals cannot see it. Stated by the tare
  // that made the fit; unknown (nullopt) for fits stored before it was, when the budget takes
  // the run's own zero reading and h0 as the estimate (uncertainty_budget.hpp).
  std::optional<double> offset_sigma;

  double operator()(double speed) const { return (a * speed + b) * speed + c; }
  double slope(double speed) const { return 2.0 * a * speed + b; }
  // Standard uncertainty of y(U) from the fit's covariance alone (U exact).
  double sigma(double speed) const;
};

// Refuses (tl::InputError) fewer than 3 distinct speeds, mismatched lengths, non-finite values.
DeflectionFit fit_window_deflection(const std::vector<double>& speeds,
                                    const std::vector<double>& z_errors);

// A fit given by its coefficients (e.g. the thesis's curve), with no data and no uncertainty.
DeflectionFit deflection_from_coefficients(double a, double b, double c);

}  // namespace tl::calibration
