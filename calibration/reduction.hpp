// A measured point reduced to wall-axis loads at the pivot and coefficients with uncertainties.
#pragma once

#include <optional>

#include "calibration/corrections.hpp"
#include "calibration/dynamometer.hpp"
#include "calibration/matrix_fit.hpp"
#include "calibration/uncertainty_budget.hpp"
#include "common/load.hpp"
#include "common/rig_defaults.hpp"

namespace tl::calibration {

// A value and its standard uncertainty (one standard deviation, same unit).
struct Uncertain {
  double value = 0.0;
  double sigma = 0.0;
};

// Everything one point's reduction needs. SI throughout.
struct PointInput {
  Load6 volts = Load6::Zero();       // mean of the 500 samples per channel, V
  Load6 volts_sem = Load6::Zero();   // standard error of that mean per channel, V
  Load6 zero_volts = Load6::Zero();  // zero-speed reading of the same run, V
  Load6 zero_sem = Load6::Zero();

  Balance balance;  // C in SI with its statistics (balance_in_si)

  Manometer manometer;
  double h = 0.0, h0 = 0.0;  // manometer heights in manometer.height_unit
  double sigma_h = 0.0, sigma_h0 = 0.0;
  double shaft_radius = rig_defaults::kShaftRadius;

  Uncertain speed;  // tunnel speed U, m/s (> 0)
  std::optional<DeflectionFit> deflection;

  DynamometerFrame frame;
  Eigen::Vector3d pivot = Eigen::Vector3d::Zero();

  double rho = rig_defaults::kWaterDensity;  // water density, kg/m³
  double area = 0.0;        // S, frontal area, m²
  double length = 0.0;      // L, body length, m
  double gap_over_d = 0.0;  // carried through to the result
  double pitch = 0.0;       // rad, carried through

  // The rig's Type B uncertainties (none declared by default) and the time from the zero
  // reading to this point, for its drift.
  TypeBUncertainties type_b;
  double seconds_since_zero = 0.0;
  // When a closing zero reading brackets the point with the opening one, zero_volts and
  // zero_sem are the line between them (zero_between) and this is the bound of the drift's
  // departure from it, per channel: the zero_drift source, instead of rate·Δt from the opening
  // reading alone.
  std::optional<Load6> zero_departure_bound;
};

struct ReducedPoint {
  Load6 dynamometer_load = Load6::Zero();  // C·(l − zero) at the centre, dynamometer axes
  Load6 shaft_correction = Load6::Zero();  // subtracted, dynamometer axes
  double deflection_correction = 0.0;      // subtracted from dynamometer Fz, N
  Load6 load = Load6::Zero();              // corrected, wall axes, moments about the pivot
  Matrix6 load_covariance = Matrix6::Zero();
  Load6 load_sigma = Load6::Zero();
  double q = 0.0;  // ½ρU², Pa
  double delta_p = 0.0;
  // Cs = −Fz/(qS) (towards the wall), Cx, Cy, Cz = F/(qS), Cm = My/(qSL) (+ turns bow away).
  Uncertain cs, cx, cy, cz, cm;
  double gap_over_d = 0.0, pitch = 0.0;
  // Each source's contribution; the sigmas above and load_covariance are its root sum.
  UncertaintyBudget budget;
};

// Throws tl::InputError for a non-positive speed, area or length or non-finite input.
// Uncertainties are the budget's (calibration/uncertainty_budget.hpp): first-order propagation
// of every declared source; S and L are exact (the vehicle's geometry).
ReducedPoint reduce_point(const PointInput& input);

// The inverse of the correction steps, for the mock tunnel: what the balance reads (at its
// centre, on its axes, before C⁻¹) when the model carries `wall_load` (wall axes, about the
// pivot), the shaft-end pressure has changed by `delta_p` and the window adds `deflection_z`
// (N, dynamometer z). volts = zero + C⁻¹ · dynamometer_load_for(...).
Load6 dynamometer_load_for(const Load6& wall_load, const DynamometerFrame& frame,
                           const Eigen::Vector3d& pivot, double delta_p, double shaft_radius,
                           double deflection_z);

}  // namespace tl::calibration
