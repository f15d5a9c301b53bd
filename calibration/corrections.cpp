// The zero line between two zero readings, the shaft-pressure load and the window-deflection fit.
#include "calibration/corrections.hpp"

#include <Eigen/LU>
#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <set>

#include "common/error.hpp"

namespace tl::calibration {

ZeroLine zero_between(const ZeroReading& opening, const ZeroReading& closing, double t, double span,
                      double rate_bound) {
  if (!(span > 0) || !std::isfinite(span))
    throw InputError("", 0, "closing zero reading",
                     "must be taken after the opening one (seconds between them > 0)");
  if (!(rate_bound >= 0)) throw InputError("", 0, "zero_drift_v_per_s", "must not be negative");
  ZeroLine line;
  const double a = std::clamp(t, 0.0, span);  // from the opening reading
  const double b = span - a;                  // to the closing reading
  const double w = a / span;
  line.closing_weight = w;
  line.volts = (1.0 - w) * opening.volts + w * closing.volts;
  for (int k = 0; k < 6; ++k) {
    line.sem(k) = std::hypot((1.0 - w) * opening.sem(k), w * closing.sem(k));
    // A zero z(t) with |z'| ≤ R through both readings stays within z0 ± R a and z1 ± R b; the
    // line z0 + s a (s the measured mean rate) lies inside, and the farthest z can be from it is
    // (R ∓ s) a on one side, (R ± s) b on the other.
    const double slope = (closing.volts(k) - opening.volts(k)) / span;
    const double R = rate_bound + std::abs(slope);
    const double above = std::min((R - slope) * a, (R + slope) * b);
    const double below = std::min((R + slope) * a, (R - slope) * b);
    line.departure_bound(k) = std::max({above, below, 0.0});
  }
  return line;
}

double shaft_pressure_change(const Manometer& manometer, double h, double h0) {
  return manometer.fluid_density * manometer.gravity * (h - h0) * manometer.height_unit;
}

Load6 shaft_pressure_load(double delta_p, double shaft_radius) {
  Load6 load = Load6::Zero();
  // Pressure pushes on the end face along −(outward normal) = −z; its change does the same.
  load(2) = -delta_p * M_PI * shaft_radius * shaft_radius;
  return load;
}

double DeflectionFit::sigma(double speed) const {
  const Eigen::Vector3d g(speed * speed, speed, 1.0);
  return std::sqrt(std::max(0.0, g.dot(covariance * g)));
}

DeflectionFit fit_window_deflection(const std::vector<double>& speeds,
                                    const std::vector<double>& z_errors) {
  const std::string field = "window deflection tare";
  if (speeds.size() != z_errors.size())
    throw InputError("", 0, field,
                     std::to_string(speeds.size()) + " speeds but " +
                         std::to_string(z_errors.size()) + " Z-force errors");
  for (std::size_t i = 0; i < speeds.size(); ++i)
    if (!std::isfinite(speeds[i]) || !std::isfinite(z_errors[i]))
      throw InputError("", 0, field, "point " + std::to_string(i + 1) + " is not finite");
  const std::set<double> distinct(speeds.begin(), speeds.end());
  if (distinct.size() < 3)
    throw InputError("", 0, field,
                     "a quadratic in U needs at least 3 distinct tunnel speeds, got " +
                         std::to_string(distinct.size()));

  const auto n = static_cast<Eigen::Index>(speeds.size());
  Eigen::MatrixXd A(n, 3);
  Eigen::VectorXd y(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const double u = speeds[static_cast<std::size_t>(i)];
    A.row(i) << u * u, u, 1.0;
    y(i) = z_errors[static_cast<std::size_t>(i)];
  }
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(A);
  const Eigen::Vector3d p = qr.solve(y);

  DeflectionFit fit;
  fit.a = p(0);
  fit.b = p(1);
  fit.c = p(2);
  fit.speeds = speeds;
  fit.errors = z_errors;
  const Eigen::VectorXd r = A * p - y;
  fit.residual_rms = std::sqrt(r.squaredNorm() / static_cast<double>(n));
  fit.dof = static_cast<int>(n) - 3;
  if (fit.dof > 0) {
    const double s2 = r.squaredNorm() / fit.dof;
    fit.covariance = s2 * (A.transpose() * A).inverse();
  }
  return fit;
}

DeflectionFit deflection_from_coefficients(double a, double b, double c) {
  DeflectionFit fit;
  fit.a = a;
  fit.b = b;
  fit.c = c;
  return fit;
}

}  // namespace tl::calibration
