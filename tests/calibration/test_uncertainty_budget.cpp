// The uncertainty budget against a 20 000-draw Monte Carlo over every source it declares, each
// drawn from its stated distribution and the point recomputed (C refitted from the perturbed
// weights and arms); and the budget's own bookkeeping (shares, root sum).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <optional>
#include <random>

#include "calibration/reduction.hpp"
#include "calibration/uncertainty_budget.hpp"
#include "common/units.hpp"
#include "tests/calibration/synthetic.hpp"

namespace tl::calibration {
namespace {

constexpr double kIn = units::kInch;

struct BudgetRig {
  LoadUnits units{"lb", "in"};
  LoadCases cases;  // Table 5.2 with noisy readings (so Σ is not zero)
  Balance balance;
  PointInput in;

  BudgetRig() {
    std::mt19937_64 rng(5);
    cases = testing::noisy_cases(testing::exact_cases(testing::table_5_2(), testing::known_C()),
                                 rng, 0.0, 2e-3);
    balance = balance_in_si(fit_calibration(cases), units, cases);
    in.balance = balance;
    // A point with a sizeable load on every component: each source moves Cs and Cm.
    in.zero_volts << 0.01, -0.02, 0.03, 0.005, -0.004, 0.002;
    in.volts = in.zero_volts + (Load6() << 0.3, -0.2, 0.8, 0.4, -0.3, 0.2).finished();
    in.volts_sem.setConstant(3e-4);
    in.zero_sem.setConstant(2e-4);
    in.h = 10.0;
    in.h0 = 40.0;
    in.sigma_h = in.sigma_h0 = 0.3;
    in.speed = {6.0, 0.03};
    std::vector<double> tare_u = {2, 3, 4, 5, 6, 7, 8};
    std::vector<double> y;
    for (double u : tare_u) y.push_back(-0.01 * u * u + 0.02 * u + 0.1 + 0.01 * std::sin(u));
    in.deflection = fit_window_deflection(tare_u, y);
    in.deflection->offset_sigma = 0.02;
    in.frame = DynamometerFrame::behind_wall(3 * kIn, 5 * kIn);
    in.rho = 998.2;
    in.area = M_PI * std::pow(2 * kIn, 2);
    in.length = 24 * kIn;
    in.seconds_since_zero = 120.0;
    in.type_b = {0.001 * kIn, 0.5, 5e-4, 0.01 * kIn, 5e-6};
  }
};

TEST(UncertaintyBudget, EverySourceIsListedAndTheSharesAddUpToOne) {
  const BudgetRig s;
  const ReducedPoint p = reduce_point(s.in);
  std::vector<std::string> names;
  for (const auto& l : p.budget.lines) names.push_back(l.source);
  for (const char* want : {"point_scatter", "zero_scatter", "zero_drift", "calibration_fit",
                           "calibration_weights", "calibration_arms", "manometer_h",
                           "manometer_h0", "shaft_radius", "deflection_fit", "tare_zero_and_h0",
                           "speed", "water_density"})
    EXPECT_NE(std::find(names.begin(), names.end(), want), names.end()) << want;
  for (int i : {0, 4}) {
    double shares = 0, squares = 0;
    for (std::size_t k = 0; k < p.budget.lines.size(); ++k) {
      shares += p.budget.share(k, i);
      squares += std::pow(p.budget.lines[k].contribution(i), 2);
    }
    // Independent sources: the variances add, so the shares sum to 1 to rounding.
    EXPECT_NEAR(shares, 1.0, 1e-12);
    EXPECT_NEAR(std::sqrt(squares), i == 0 ? p.cs.sigma : p.cm.sigma, 1e-12 * p.cs.sigma + 1e-18);
  }
  // The figure: 0.001 in of shaft radius is ΔP·2πr·δr of force; Cs moves by its q·S share.
  const double dp = shaft_pressure_change(s.in.manometer, s.in.h, s.in.h0);
  const double expected = std::abs(dp * 2 * M_PI * s.in.shaft_radius * 0.001 * kIn) / (p.q * s.in.area);
  for (const auto& l : p.budget.lines)
    if (l.source == "shaft_radius") {
      EXPECT_NEAR(l.contribution(0), expected, 1e-12 * expected);
    }
}

// Every declared source drawn from its distribution; the point recomputed; the spread of Cs and
// Cm against the budget's combined u.
// With a closing zero reading the drift is corrected: the zero_drift source is then the bound of
// the drift's departure from the line, rectangular, in place of rate·Δt from the opening reading.
TEST(UncertaintyBudget, AClosingZeroMakesTheDriftSourceTheDepartureFromTheLine) {
  BudgetRig s;
  auto drift_line = [](const ReducedPoint& p) {
    for (const auto& line : p.budget.lines)
      if (line.source == "zero_drift") return std::optional<BudgetLine>(line);
    return std::optional<BudgetLine>();
  };
  const auto before = drift_line(reduce_point(s.in));
  ASSERT_TRUE(before);
  EXPECT_NEAR(before->u, 5e-6 * 120.0 / std::sqrt(3.0), 1e-15);  // rate·Δt/√3
  EXPECT_THAT(before->what, ::testing::HasSubstr("rate·Δt"));

  Load6 bound;
  bound << 1e-4, 2e-4, 0.0, 5e-5, 3e-4, 1e-5;
  s.in.zero_departure_bound = bound;
  const ReducedPoint p = reduce_point(s.in);
  const auto after = drift_line(p);
  ASSERT_TRUE(after);
  EXPECT_EQ(after->distribution, "rectangular");
  EXPECT_NEAR(after->u, 3e-4 / std::sqrt(3.0), 1e-15);
  EXPECT_THAT(after->what, ::testing::HasSubstr("closing zero"));
  // Its contribution is C·(bound/√3) carried to Cs like any per-channel volts: zero bounds, none.
  s.in.zero_departure_bound = Load6::Zero();
  EXPECT_FALSE(drift_line(reduce_point(s.in)));
}

TEST(UncertaintyBudget, LinearPropagationMatchesA20000DrawMonteCarlo) {
  const BudgetRig s;
  const ReducedPoint nominal = reduce_point(s.in);
  const auto& tb = s.in.type_b;
  std::mt19937_64 rng(2026);
  std::normal_distribution<double> n(0.0, 1.0);
  std::uniform_real_distribution<double> flat(-1.0, 1.0);
  const Load6 si = s.units.load_to_si();
  // C's statistical part, cov(c_ij, c_kl) = Σ_ik G_jl: C + A Z Bᵀ with A Aᵀ = Σ, B Bᵀ = G.
  const Eigen::SelfAdjointEigenSolver<Matrix6> es(s.balance.residual_covariance),
      eg(s.balance.gram_inverse);
  const Matrix6 Sa = es.eigenvectors() * es.eigenvalues().cwiseMax(0).cwiseSqrt().asDiagonal();
  const Matrix6 Sg = eg.eigenvectors() * eg.eigenvalues().cwiseMax(0).cwiseSqrt().asDiagonal();
  // Cases grouped by sequence: the same arm for every weight of one.
  const auto schedule = testing::table_5_2();
  const auto N = static_cast<Eigen::Index>(s.cases.size());
  Eigen::MatrixXd L(N, 6), F(N, 6);
  std::vector<int> group;
  for (std::size_t q = 0, c = 0; q < schedule.sequences.size(); ++q)
    for (std::size_t w = 0; w < schedule.sequences[q].weights.size(); ++w, ++c) group.push_back(int(q));
  for (Eigen::Index c = 0; c < N; ++c) {
    L.row(c) = s.cases[std::size_t(c)].readings.transpose();
    F.row(c) = s.cases[std::size_t(c)].applied.cwiseProduct(si).transpose();
  }
  const int M = 20000;
  std::vector<double> cs, cm;
  for (int m = 0; m < M; ++m) {
    PointInput in = s.in;
    Eigen::MatrixXd Fp = F;
    for (Eigen::Index c = 0; c < N; ++c) Fp.row(c) *= 1.0 + tb.weight_relative * n(rng);
    std::vector<Eigen::Vector3d> arm_error(schedule.sequences.size());
    for (auto& e : arm_error) e = tb.lever_arm_m * Eigen::Vector3d(n(rng), n(rng), n(rng));
    for (Eigen::Index c = 0; c < N; ++c) {
      const Eigen::Vector3d f = Fp.row(c).head<3>().transpose();
      Fp.row(c).tail<3>() += arm_error[std::size_t(group[std::size_t(c)])].cross(f).transpose();
    }
    Matrix6 Z;
    for (int i = 0; i < 36; ++i) Z(i) = n(rng);
    in.balance.C = least_squares_matrix(L, Fp) + Sa * Z * Sg.transpose();
    for (int j = 0; j < 6; ++j) {
      in.volts(j) += in.volts_sem(j) * n(rng);
      // The zero drifts by up to ±rate·Δt (rectangular), independently per channel.
      in.zero_volts(j) += in.zero_sem(j) * n(rng) + tb.zero_drift_v_per_s * in.seconds_since_zero * flat(rng);
    }
    in.h += in.sigma_h * n(rng);
    in.h0 += in.sigma_h0 * n(rng);
    in.shaft_radius += tb.shaft_radius_m * n(rng);
    in.rho += tb.water_density_kgm3 * n(rng);
    in.speed.value += in.speed.sigma * n(rng);
    // The fit's (a, b, c) from their covariance, and the tare's common offset in c.
    const Eigen::Matrix3d Lc = Eigen::LLT<Eigen::Matrix3d>(in.deflection->covariance).matrixL();
    const Eigen::Vector3d d = Lc * Eigen::Vector3d(n(rng), n(rng), n(rng));
    in.deflection->a += d(0);
    in.deflection->b += d(1);
    in.deflection->c += d(2) + *in.deflection->offset_sigma * n(rng);
    const ReducedPoint p = reduce_point(in);
    cs.push_back(p.cs.value);
    cm.push_back(p.cm.value);
  }
  auto sd = [&](const std::vector<double>& v) {
    double mean = 0, ss = 0;
    for (double x : v) mean += x / M;
    for (double x : v) ss += (x - mean) * (x - mean);
    return std::sqrt(ss / (M - 1));
  };
  // The sample sd of 20 000 draws has a relative standard error 1/√(2(M−1)) = 0.5 %; allow four
  // (2 %). Nonlinearity is far smaller: q ∝ U² with σ_U/U = 0.5 % and π r² with δr/r = 1e-3
  // give second-order terms ~1e-5 of u; the drift is drawn rectangular, the budget's u being
  // that distribution's standard deviation, and the sum of 13 sources is near normal anyway.
  const double tol = 4.0 / std::sqrt(2.0 * (M - 1));
  EXPECT_NEAR(sd(cs) / nominal.cs.sigma, 1.0, tol) << sd(cs) << " vs " << nominal.cs.sigma;
  EXPECT_NEAR(sd(cm) / nominal.cm.sigma, 1.0, tol) << sd(cm) << " vs " << nominal.cm.sigma;
}

}  // namespace
}  // namespace tl::calibration
