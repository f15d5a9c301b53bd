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
  if (!in.balance.C.allFinite()) throw InputError("", 0, "calibration", "C is not finite");
  for (double x : {in.h, in.h0, in.sigma_h, in.sigma_h0, in.speed.sigma})
    if (!std::isfinite(x))
      throw InputError("", 0, "manometer/speed", "contains a non-finite value");
  in.frame.validate();

  ReducedPoint out;
  out.gap_over_d = in.gap_over_d;
  out.pitch = in.pitch;
  const double U = in.speed.value;
  const Matrix6& C = in.balance.C;

  const Load6 v = zero_corrected(in.volts, in.zero_volts);
  out.dynamometer_load = C * v;

  out.delta_p = shaft_pressure_change(in.manometer, in.h, in.h0);
  // The shaft load per pascal, seen at the dynamometer centre on its axes (linear in ΔP).
  const Load6 shaft_per_pa =
      to_dynamometer_axes(shaft_pressure_load(1.0, in.shaft_radius), in.frame, in.pivot);
  out.shaft_correction = out.delta_p * shaft_per_pa;

  Load6 ez = Load6::Zero();
  ez(2) = 1.0;  // the deflection tare is a Z-force error on the dynamometer's axes
  out.deflection_correction = in.deflection ? (*in.deflection)(U) : 0.0;

  const Load6 corrected =
      out.dynamometer_load - out.shaft_correction - out.deflection_correction * ez;
  const Matrix6 T = model_axes_transform(in.frame, in.pivot);
  out.load = T * corrected;

  // Covariance of `corrected` from the sources independent of U.
  Load6 var_v = in.volts_sem.cwiseAbs2() + in.zero_sem.cwiseAbs2();
  Matrix6 cov = C * var_v.asDiagonal() * C.transpose();
  // f_i = Σ_j c_ij v_j with cov(c_ij, c_kl) = Σ_ik G_jl ⇒ cov(f_i, f_k) = Σ_ik vᵀ G v.
  cov += in.balance.residual_covariance * v.dot(in.balance.gram_inverse * v);
  const double dp_dh = in.manometer.fluid_density * in.manometer.gravity * in.manometer.height_unit;
  const double var_dp = dp_dh * dp_dh * (in.sigma_h * in.sigma_h + in.sigma_h0 * in.sigma_h0);
  cov += var_dp * shaft_per_pa * shaft_per_pa.transpose();
  if (in.deflection) {
    const double s = in.deflection->sigma(U);
    cov += s * s * ez * ez.transpose();
  }
  // ∂corrected/∂U, through y(U) only; q's dependence is added below.
  const Load6 dU = in.deflection ? Load6(-in.deflection->slope(U) * ez) : Load6::Zero();
  const double var_u = in.speed.sigma * in.speed.sigma;

  out.load_covariance = T * cov * T.transpose() + var_u * (T * dU) * (T * dU).transpose();
  out.load_sigma = out.load_covariance.diagonal().cwiseMax(0.0).cwiseSqrt();

  out.q = dynamic_pressure(in.rho, U);
  // Rows: Cs, Cx, Cy, Cz, Cm as linear functions of the wall-axis load, divided by q later.
  const Eigen::Matrix<double, 5, 6> B = coefficient_matrix(in.area, in.length);
  const Eigen::Matrix<double, 5, 1> k = B * out.load / out.q;
  const Eigen::Matrix<double, 5, 6> JF = B * T / out.q;
  // q = ½ρU² ⇒ ∂(W/q)/∂U = (∂W/∂U)/q − 2(W/q)/U.
  const Eigen::Matrix<double, 5, 1> kU = JF * dU - 2.0 * k / U;
  const Eigen::Matrix<double, 5, 5> cov_k = JF * cov * JF.transpose() + var_u * kU * kU.transpose();

  Uncertain* coeffs[5] = {&out.cs, &out.cx, &out.cy, &out.cz, &out.cm};
  for (int i = 0; i < 5; ++i) *coeffs[i] = {k(i), std::sqrt(std::max(0.0, cov_k(i, i)))};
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
