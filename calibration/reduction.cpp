// Reduction of one point: volts → corrected loads at the pivot → coefficients, with uncertainty.
#include "calibration/reduction.hpp"

#include <cmath>

#include "common/coefficients.hpp"
#include "common/error.hpp"

namespace tl::calibration {
namespace {

void require_positive(double v, const char* field) {
  if (!(std::isfinite(v) && v > 0.0))
    throw InputError("", 0, field, "must be a positive finite number");
}

void require_finite(const Load6& v, const char* field) {
  if (!v.allFinite()) throw InputError("", 0, field, "contains a non-finite value");
}

}  // namespace

ReducedPoint reduce_point(const PointInput& in) {
  require_positive(in.speed.value, "speed");
  require_positive(in.area, "area");
  require_positive(in.length, "length");
  require_positive(in.rho, "rho");
  require_positive(in.shaft_radius, "shaft_radius");
  require_finite(in.volts, "volts");
  require_finite(in.volts_sem, "volts_sem");
  require_finite(in.zero_volts, "zero_volts");
  require_finite(in.zero_sem, "zero_sem");
  if (in.zero_departure_bound) require_finite(*in.zero_departure_bound, "zero_departure_bound");
  if (!in.balance.C.allFinite()) throw InputError("", 0, "calibration", "C is not finite");
  for (double x : {in.h, in.h0, in.sigma_h, in.sigma_h0, in.speed.sigma, in.seconds_since_zero,
                   in.type_b.shaft_radius_m, in.type_b.water_density_kgm3,
                   in.type_b.weight_relative, in.type_b.lever_arm_m,
                   in.type_b.zero_drift_v_per_s})
    if (!std::isfinite(x))
      throw InputError("", 0, "manometer/speed/uncertainties", "contains a non-finite value");
  for (double u : {in.sigma_h, in.sigma_h0, in.speed.sigma, in.seconds_since_zero,
                   in.type_b.shaft_radius_m, in.type_b.water_density_kgm3,
                   in.type_b.weight_relative, in.type_b.lever_arm_m,
                   in.type_b.zero_drift_v_per_s})
    if (u < 0)
      throw InputError("", 0, "uncertainties", "a standard uncertainty or a time is negative");
  in.frame.validate();

  ReducedPoint out;
  out.gap_over_d = in.gap_over_d;
  out.pitch = in.pitch;
  const double U = in.speed.value;
  const Matrix6& C = in.balance.C;
  if (in.balance.case_readings.rows() != in.balance.case_loads.rows() ||
      (in.balance.case_readings.rows() > 0 && in.balance.case_readings.cols() != 6))
    throw InputError("", 0, "calibration", "its cases' readings and loads do not pair up");

  const Load6 v = zero_corrected(in.volts, in.zero_volts);
  out.dynamometer_load = C * v;

  out.delta_p = shaft_pressure_change(in.manometer, in.h, in.h0);
  // The shaft load per pascal, seen at the dynamometer centre on its axes (linear in ΔP).
  const Load6 shaft_per_pa =
      to_dynamometer_axes(shaft_pressure_load(1.0, in.shaft_radius), in.frame, in.pivot);
  out.shaft_correction = out.delta_p * shaft_per_pa;

  // The deflection tare is a Z-force error on the dynamometer's axes.
  out.deflection_correction = in.deflection ? (*in.deflection)(U) : 0.0;
  Load6 corrected = out.dynamometer_load - out.shaft_correction;
  corrected(2) -= out.deflection_correction;
  const Matrix6 T = model_axes_transform(in.frame, in.pivot);
  out.load = T * corrected;

  out.q = dynamic_pressure(in.rho, U);
  const Eigen::Matrix<double, 5, 1> k =
      coefficient_matrix(in.area, in.length) * out.load / out.q;
  Uncertain* coeffs[5] = {&out.cs, &out.cx, &out.cy, &out.cz, &out.cm};
  for (int i = 0; i < 5; ++i) coeffs[i]->value = k(i);
  out.budget = uncertainty_budget(in, out);
  out.load_covariance = out.budget.load_covariance;
  out.load_sigma = out.load_covariance.diagonal().cwiseMax(0.0).cwiseSqrt();
  for (int i = 0; i < 5; ++i) coeffs[i]->sigma = out.budget.combined(i);
  return out;
}

Load6 dynamometer_load_for(const Load6& wall_load, const DynamometerFrame& frame,
                           const Eigen::Vector3d& pivot, double delta_p, double shaft_radius,
                           double deflection_z) {
  Load6 seen = to_dynamometer_axes(wall_load, frame, pivot);
  seen += to_dynamometer_axes(shaft_pressure_load(delta_p, shaft_radius), frame, pivot);
  seen(2) += deflection_z;
  return seen;
}

}  // namespace tl::calibration
