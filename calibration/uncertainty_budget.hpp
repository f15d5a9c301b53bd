// A reduced point's uncertainty budget (GUM, JCGM 100:2008 §5): each source's contribution.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "common/load.hpp"

namespace tl::calibration {

struct PointInput;
struct ReducedPoint;

// The rig's Type B standard uncertainties (k = 1), SI. Zero means "not declared": the
// source is left out of the budget. The rig's defaults and their reasons are in
// common/rig_defaults.hpp and docs/uncertainty.md.
struct TypeBUncertainties {
  double shaft_radius_m = 0.0;        // the seal area π r² of the shaft end
  double water_density_kgm3 = 0.0;    // ρ in q = ½ρU²
  double weight_relative = 0.0;       // each calibration weight, relative (independent weights)
  double lever_arm_m = 0.0;           // each lever arm, per axis (one arm per sequence)
  double zero_drift_v_per_s = 0.0;    // bound of the zero's drift rate: rectangular ±rate·Δt
};

// Coefficients in the order Cs, Cx, Cy, Cz, Cm (coefficient_matrix's rows).
using Coefficient5 = Eigen::Matrix<double, 5, 1>;

// One source: what it is, its standard uncertainty and its contribution |∂y/∂x|·u(x) to each
// coefficient and to each wall-axis load. A source of several inputs (six channels, the
// calibration's 36 entries) lists the largest input's u and combines its inputs with their
// covariance; sources are mutually independent, so the shares of the variance add up to 1.
struct BudgetLine {
  std::string source;        // a key: "point_scatter", "manometer_h0", ... (docs/uncertainty.md)
  std::string what;          // for people: what u is the standard uncertainty of
  double u = 0.0;            // standard uncertainty (k = 1) of the input, in `unit`
  std::string unit;          // SI: "V", "m", "kg/m^3", "m/s", "N", "1" (relative)
  std::string distribution;  // "normal" or "rectangular" (what a Monte Carlo draws)
  Coefficient5 contribution = Coefficient5::Zero();  // u_i(Cs), u_i(Cx), ..., u_i(Cm)
  Load6 load_contribution = Load6::Zero();          // u_i(Fx) ... u_i(Mz), wall axes, SI
};

struct UncertaintyBudget {
  std::vector<BudgetLine> lines;
  Eigen::Matrix<double, 5, 5> coefficient_covariance = Eigen::Matrix<double, 5, 5>::Zero();
  Matrix6 load_covariance = Matrix6::Zero();  // wall axes about the pivot

  // Combined standard uncertainty of coefficient i (0 = Cs ... 4 = Cm): the root sum.
  double combined(int i) const;
  // The share of coefficient i's variance that line `line` carries (0..1).
  double share(std::size_t line, int i) const;
};

// First-order (Jacobian) propagation of every declared source through the reduction of
// `input` to `reduced` (reduce_point's result for it). The sources, in this order:
//   point_scatter, zero_scatter   the six means' σ/√n_eff (PointInput::volts_sem, zero_sem)
//   zero_drift                     the zero's drift between the zero reading and the point
//                                  (with a closing zero reading: its departure from the line)
//   calibration_fit                C's statistical uncertainty, cov(c_ij, c_kl) = Σ_ik G_jl
//   calibration_weights            each case's weight (C refitted: ∂C = ∂F Lᵀ G)
//   calibration_arms               each sequence's lever arm, per axis (shared by its cases)
//   manometer_h, manometer_h0      the point's two manometer readings
//   shaft_radius                   the seal area of the shaft end
//   deflection_fit                 the window-deflection fit's (a, b, c) from its residuals
//   tare_zero_and_h0               the tare's one zero reading and h0, common to every tare
//                                  point and so in the fit's constant c where its residuals
//                                  cannot see them
//   speed, water_density           through q = ½ρU² (and U through the deflection y(U))
UncertaintyBudget uncertainty_budget(const PointInput& input, const ReducedPoint& reduced);

}  // namespace tl::calibration
