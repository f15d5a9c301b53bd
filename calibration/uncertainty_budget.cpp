// The uncertainty budget of one reduced point: a sensitivity matrix per source, their root sum.
#include "calibration/uncertainty_budget.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>

#include "calibration/reduction.hpp"
#include "common/coefficients.hpp"

namespace tl::calibration {
namespace {

// A source as the perturbation it makes: column m of `dyn` is the change of the corrected
// dynamometer load (before the move to wall axes) for one standard uncertainty of its input m,
// `direct` the change it makes to the coefficients other than through the load (q = ½ρU²). The
// inputs of one source are independent once written this way (a covariance is factored first).
struct Perturbation {
  Eigen::Matrix<double, 6, Eigen::Dynamic> dyn;
  Eigen::Matrix<double, 5, Eigen::Dynamic> direct;
  explicit Perturbation(Eigen::Index columns)
      : dyn(Eigen::MatrixXd::Zero(6, columns)), direct(Eigen::MatrixXd::Zero(5, columns)) {}
};

// Columns F with F Fᵀ = `cov` (a symmetric positive semi-definite covariance).
Eigen::MatrixXd covariance_factor(const Matrix6& cov) {
  const Eigen::SelfAdjointEigenSolver<Matrix6> eig(0.5 * (cov + cov.transpose()));
  return eig.eigenvectors() * eig.eigenvalues().cwiseMax(0.0).cwiseSqrt().asDiagonal();
}

Load6 unit_z() {
  Load6 ez = Load6::Zero();
  ez(2) = 1.0;  // the deflection tare is a Z-force error on the dynamometer's axes
  return ez;
}

// Cases of one sequence share its arm: their applied load per unit force, (d, r × d), is the
// same. Rounded so that the same arm typed twice is one group.
using ArmKey = std::tuple<long long, long long, long long, long long, long long, long long>;
ArmKey arm_key(const Load6& load) {
  const double f = load.head<3>().norm();
  ArmKey k;
  auto round = [](double x) { return std::llround(x * 1e6); };
  const Load6 u = f > 0 ? Load6(load / f) : Load6(Load6::Zero());
  k = {round(u(0)), round(u(1)), round(u(2)), round(u(3)), round(u(4)), round(u(5))};
  return k;
}

}  // namespace

double UncertaintyBudget::combined(int i) const {
  return std::sqrt(std::max(0.0, coefficient_covariance(i, i)));
}

double UncertaintyBudget::share(std::size_t line, int i) const {
  const double total = coefficient_covariance(i, i);
  if (!(total > 0.0)) return 0.0;
  const double c = lines.at(line).contribution(i);
  return c * c / total;
}

UncertaintyBudget uncertainty_budget(const PointInput& in, const ReducedPoint& out) {
  const Matrix6& C = in.balance.C;
  const double U = in.speed.value;
  const Load6 v = in.volts - in.zero_volts;
  const Load6 ez = unit_z();
  const Load6 shaft_per_pa =
      to_dynamometer_axes(shaft_pressure_load(1.0, in.shaft_radius), in.frame, in.pivot);
  const double dp_dh = in.manometer.fluid_density * in.manometer.gravity * in.manometer.height_unit;
  const Matrix6 T = model_axes_transform(in.frame, in.pivot);
  const Eigen::Matrix<double, 5, 6> JF = coefficient_matrix(in.area, in.length) * T / out.q;
  const Coefficient5 k(out.cs.value, out.cx.value, out.cy.value, out.cz.value, out.cm.value);
  // The calibration's cases, as C is fitted from them: l_kᵀ G v is how much case k's applied
  // load weighs in this point's C·v (C = F Lᵀ G, so ∂(C v) = Σ_k ∂F_k (l_kᵀ G v)).
  const Eigen::MatrixXd& L = in.balance.case_readings;
  const Eigen::MatrixXd& F = in.balance.case_loads;
  const Eigen::VectorXd weight_in_point =
      L.rows() > 0 ? Eigen::VectorXd(L * (in.balance.gram_inverse * v)) : Eigen::VectorXd();

  UncertaintyBudget budget;
  auto add = [&](BudgetLine line, const Perturbation& p) {
    const Eigen::MatrixXd K = JF * p.dyn + p.direct;
    const Eigen::MatrixXd W = T * p.dyn;
    const Eigen::Matrix<double, 5, 5> ck = K * K.transpose();
    const Matrix6 cw = W * W.transpose();
    if (!(ck.diagonal().maxCoeff() > 0.0) && !(cw.diagonal().maxCoeff() > 0.0)) return;
    line.contribution = ck.diagonal().cwiseSqrt();
    line.load_contribution = cw.diagonal().cwiseSqrt();
    budget.coefficient_covariance += ck;
    budget.load_covariance += cw;
    budget.lines.push_back(std::move(line));
  };
  auto per_channel = [&](const char* source, const char* what, const Load6& u,
                         const char* distribution) {
    Perturbation p(6);
    p.dyn = C * u.asDiagonal();
    add({source, what, u.maxCoeff(), "V", distribution}, p);
  };

  per_channel("point_scatter",
              "standard error σ/√n_eff of the point's mean, largest of the six channels",
              in.volts_sem, "normal");
  per_channel("zero_scatter",
              in.zero_departure_bound
                  ? "standard error of the zero subtracted, the line in time between the opening "
                    "and closing zero readings, from their σ/√n_eff, largest of the six channels"
                  : "standard error σ/√n_eff of the zero reading's mean, largest of the six "
                    "channels",
              in.zero_sem, "normal");
  // Drift: with a closing zero reading, the drift is corrected (the line between the two) and
  // what is left is how far it may have strayed from the line; without one, the zero moved by an
  // unknown amount within ±rate·Δt since it was read. Rectangular (u = half-width/√3), each
  // channel on its own.
  if (in.zero_departure_bound)
    per_channel("zero_drift",
                "departure of each channel's zero from the line between the opening and closing "
                "zero readings (drift corrected), ±bound rectangular",
                *in.zero_departure_bound / std::sqrt(3.0), "rectangular");
  else if (in.type_b.zero_drift_v_per_s > 0 && in.seconds_since_zero > 0)
    per_channel("zero_drift",
                "drift of each channel's zero between the zero reading and the point, "
                "±rate·Δt rectangular",
                Load6::Constant(in.type_b.zero_drift_v_per_s * in.seconds_since_zero /
                                std::sqrt(3.0)),
                "rectangular");

  {
    // cov(C v) = Σ · vᵀ G v.
    Perturbation p(6);
    p.dyn = covariance_factor(in.balance.residual_covariance * v.dot(in.balance.gram_inverse * v));
    add({"calibration_fit", "C's entries from the least-squares fit's residuals (Σ ⊗ G)",
         std::sqrt(std::max(0.0, in.balance.residual_covariance.diagonal().maxCoeff())), "N",
         "normal"},
        p);
  }
  if (L.rows() > 0 && in.type_b.weight_relative > 0) {
    Perturbation p(L.rows());
    for (Eigen::Index c = 0; c < L.rows(); ++c)
      p.dyn.col(c) = in.type_b.weight_relative * weight_in_point(c) * F.row(c).transpose();
    add({"calibration_weights", "each calibration weight, relative, independent of the others",
         in.type_b.weight_relative, "1", "normal"},
        p);
  }
  if (L.rows() > 0 && in.type_b.lever_arm_m > 0) {
    // An arm error δr moves the moment of each of its cases by δr × F_k.
    std::map<ArmKey, std::vector<Eigen::Index>> groups;
    for (Eigen::Index c = 0; c < L.rows(); ++c) {
      const Load6 applied = F.row(c).transpose();
      if (applied.head<3>().norm() > 0) groups[arm_key(applied)].push_back(c);
    }
    Perturbation p(3 * static_cast<Eigen::Index>(groups.size()));
    Eigen::Index col = 0;
    for (const auto& [key, cases] : groups)
      for (int axis = 0; axis < 3; ++axis, ++col)
        for (Eigen::Index c : cases) {
          const Eigen::Vector3d force = F.row(c).head<3>().transpose();
          p.dyn.col(col).tail<3>() += in.type_b.lever_arm_m * weight_in_point(c) *
                                      Eigen::Vector3d::Unit(axis).cross(force);
        }
    add({"calibration_arms", "each sequence's lever arm, per axis, common to its weights",
         in.type_b.lever_arm_m, "m", "normal"},
        p);
  }
  {
    Perturbation p(1);
    p.dyn.col(0) = dp_dh * in.sigma_h * shaft_per_pa;
    add({"manometer_h", "manometer reading at speed", in.sigma_h * in.manometer.height_unit, "m",
         "normal"},
        p);
    p.dyn.col(0) = dp_dh * in.sigma_h0 * shaft_per_pa;
    add({"manometer_h0", "manometer reading at rest", in.sigma_h0 * in.manometer.height_unit,
         "m", "normal"},
        p);
  }
  if (in.type_b.shaft_radius_m > 0) {
    // The shaft correction is ΔP π r²: ∂/∂r = 2/r of it.
    Perturbation p(1);
    p.dyn.col(0) = 2.0 / in.shaft_radius * in.type_b.shaft_radius_m * out.shaft_correction;
    add({"shaft_radius", "radius of the shaft end (the seal area π r²)", in.type_b.shaft_radius_m,
         "m", "normal"},
        p);
  }
  if (in.deflection) {
    Perturbation p(1);
    p.dyn.col(0) = in.deflection->sigma(U) * ez;
    add({"deflection_fit", "window-deflection fit y(U) from its residuals", in.deflection->sigma(U),
         "N", "normal"},
        p);
    if (!in.deflection->speeds.empty()) {
      // The tare's zero and h0 shift all its Z-force errors alike: y(U) moves by a constant.
      // A fit that does not state it is taken to have had this run's balance, samples and
      // manometer: this run's zero standard error and σ(h0) stand for the tare's.
      Perturbation t(2);
      double stated = 0.0;
      if (in.deflection->offset_sigma) {
        stated = *in.deflection->offset_sigma;
        t.dyn.col(0) = stated * ez;
      } else {
        t.dyn.col(0) =
            std::sqrt((C.row(2).transpose().cwiseProduct(in.zero_sem)).squaredNorm()) * ez;
        t.dyn.col(1) = std::abs(dp_dh * in.sigma_h0 * shaft_per_pa(2)) * ez;
        stated = std::hypot(t.dyn(2, 0), t.dyn(2, 1));
      }
      add({"tare_zero_and_h0",
           in.deflection->offset_sigma
               ? "the tare's zero reading and manometer h0, common to all its points (in c)"
               : "the tare's zero reading and h0 (not stated by the fit: this run's stand in)",
           stated, "N", "normal"},
          t);
    }
  }
  if (in.speed.sigma > 0) {
    Perturbation p(1);
    if (in.deflection) p.dyn.col(0) = -in.deflection->slope(U) * in.speed.sigma * ez;
    p.direct.col(0) = -2.0 * k * in.speed.sigma / U;
    add({"speed", "tunnel speed U", in.speed.sigma, "m/s", "normal"}, p);
  }
  if (in.type_b.water_density_kgm3 > 0) {
    Perturbation p(1);
    p.direct.col(0) = -k * in.type_b.water_density_kgm3 / in.rho;
    add({"water_density", "water density ρ", in.type_b.water_density_kgm3, "kg/m^3", "normal"},
        p);
  }
  return budget;
}

}  // namespace tl::calibration
