// The least-squares C against the known truth and against independent solvers; the report;
// refusals.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/SVD>
#include <cmath>
#include <random>

#include "calibration/matrix_fit.hpp"
#include "common/error.hpp"
#include "tests/calibration/synthetic.hpp"

namespace tl::calibration {
namespace {

using testing::exact_cases;
using ::testing::HasSubstr;
using testing::known_C;
using testing::noisy_cases;
using testing::table_5_2;

void matrices(const LoadCases& cases, Eigen::MatrixXd& Lt, Eigen::MatrixXd& Ft) {
  Lt.resize(static_cast<Eigen::Index>(cases.size()), 6);
  Ft.resize(static_cast<Eigen::Index>(cases.size()), 6);
  for (std::size_t k = 0; k < cases.size(); ++k) {
    Lt.row(static_cast<Eigen::Index>(k)) = cases[k].readings.transpose();
    Ft.row(static_cast<Eigen::Index>(k)) = cases[k].applied.transpose();
  }
}

std::string refusal_message(const LoadCases& cases) {
  try {
    fit_calibration(cases);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(not refused)";
}

TEST(MatrixFit, ExactCasesGiveTheKnownCAndZeroResiduals) {
  const auto r = fit_calibration(exact_cases(table_5_2(), known_C()));
  // Exact data: only rounding separates the fit from C (condition of L ~10, entries ~40).
  EXPECT_LT((r.C - known_C()).norm() / known_C().norm(), 1e-13);
  EXPECT_LT(r.residual_rms.maxCoeff(), 1e-11);
  EXPECT_EQ(r.cases, 27);
  EXPECT_EQ(r.dof, 21);
}

TEST(MatrixFit, NoisyCasesRecoverCWithinFiveStandardErrors) {
  std::mt19937_64 rng(11);
  const auto r = fit_calibration(noisy_cases(exact_cases(table_5_2(), known_C()), rng, 0.02));
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j)
      // 5σ: over 36 entries the chance of one honest entry beyond 5σ is ~2e-5.
      EXPECT_LT(std::abs(r.C(i, j) - known_C()(i, j)), 5.0 * r.std_error(i, j)) << i << "," << j;
  // The residual RMS estimates the noise: within 35 % for 27 cases per component.
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(r.residual_rms(i), 0.02 * std::sqrt(21.0 / 27.0), 0.007);
}

TEST(MatrixFit, EqualsNormalEquationsByLdltAndJacobiSvdTo1e10) {
  std::mt19937_64 rng(3);
  const auto cases = noisy_cases(exact_cases(table_5_2(), known_C()), rng, 0.05, 1e-3);
  Eigen::MatrixXd Lt, Ft;
  matrices(cases, Lt, Ft);
  const Matrix6 C_qr = fit_calibration(cases).C;
  // Normal equations (L Lᵀ) Cᵀ = L Fᵀ by LDLT: a different algorithm on the same data.
  const Matrix6 C_ldlt = (Lt.transpose() * Lt).ldlt().solve(Lt.transpose() * Ft).transpose();
  const Matrix6 C_svd =
      Lt.jacobiSvd(Eigen::ComputeThinU | Eigen::ComputeThinV).solve(Ft).transpose();
  // cond(LᵀL) ≈ 60 here, so the normal equations lose ~2 digits of 16: 1e-10 is generous.
  EXPECT_LT((C_qr - C_ldlt).norm() / C_qr.norm(), 1e-10);
  EXPECT_LT((C_qr - C_svd).norm() / C_qr.norm(), 1e-10);
}

TEST(MatrixFit, StdErrorsMatchMonteCarloSpreadOfC) {
  // Fresh noise σ on the applied loads, M fits: the spread of each c_ij must be σ·sqrt(G_jj).
  const double sigma = 0.05;
  const int M = 2000;
  const auto exact = exact_cases(table_5_2(), known_C());
  std::mt19937_64 rng(7);
  Matrix6 sum = Matrix6::Zero(), sum2 = Matrix6::Zero(), se2 = Matrix6::Zero();
  Matrix6 G;
  for (int m = 0; m < M; ++m) {
    const auto r = fit_calibration(noisy_cases(exact, rng, sigma));
    sum += r.C;
    sum2 += r.C.cwiseAbs2();
    se2 += r.std_error.cwiseAbs2();
    G = r.gram_inverse;  // readings are exact, so G is the same every time
  }
  const Matrix6 mean = sum / M;
  const Matrix6 sd = ((sum2 - M * mean.cwiseAbs2()) / (M - 1)).cwiseSqrt();
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) {
      const double expected = sigma * std::sqrt(G(j, j));
      // The sample sd of M normal draws has relative standard error 1/sqrt(2(M−1)) = 1.6 %;
      // 6 % is 3.8 of those, and 36 entries are checked.
      EXPECT_NEAR(sd(i, j) / expected, 1.0, 0.06) << i << "," << j;
      // The reported std_error (from each fit's residuals, 21 dof) is right on average:
      // its mean square estimates σ² G_jj with relative error ~sqrt(2/(21·M)) ≈ 0.7 %.
      EXPECT_NEAR(std::sqrt(se2(i, j) / M) / expected, 1.0, 0.03) << i << "," << j;
    }
}

TEST(MatrixFit, ResidualSummariesFollowFromTheResiduals) {
  std::mt19937_64 rng(5);
  const auto cases = noisy_cases(exact_cases(table_5_2(), known_C()), rng, 0.03);
  const auto r = fit_calibration(cases);
  Eigen::MatrixXd Lt, Ft;
  matrices(cases, Lt, Ft);
  const Eigen::MatrixXd res = Lt * r.C.transpose() - Ft;
  EXPECT_LT((res - r.residuals).norm(), 1e-12);
  for (int i = 0; i < 6; ++i) {
    EXPECT_NEAR(r.residual_rms(i), std::sqrt(res.col(i).squaredNorm() / 27.0), 1e-14);
    EXPECT_DOUBLE_EQ(r.residual_max(i), res.col(i).cwiseAbs().maxCoeff());
    EXPECT_NEAR(r.residual_rms_percent(i), 100.0 * r.residual_rms(i) / r.max_applied(i), 1e-12);
  }
  // Largest applied: 20 lb pulls on Fx, Fy, Fz (±noise); 15 lb × 8 in = 120 lb·in on Mx, My.
  EXPECT_NEAR(r.max_applied(0), 20.0, 0.2);
  EXPECT_NEAR(r.max_applied(3), 120.0, 0.2);
}

TEST(MatrixFit, LeaveOneOutEqualsTheHatMatrixFormula) {
  std::mt19937_64 rng(9);
  const auto cases = noisy_cases(exact_cases(table_5_2(), known_C()), rng, 0.03);
  const auto r = fit_calibration(cases);
  ASSERT_TRUE(r.has_leave_one_out);
  Eigen::MatrixXd Lt, Ft;
  matrices(cases, Lt, Ft);
  // Deleted residual of a linear least-squares fit: e_k / (1 − h_kk), h = L(LᵀL)⁻¹Lᵀ.
  const Eigen::MatrixXd H = Lt * (Lt.transpose() * Lt).inverse() * Lt.transpose();
  for (int k = 0; k < 27; ++k)
    for (int i = 0; i < 6; ++i)
      EXPECT_NEAR(r.loo_residuals(k, i), r.residuals(k, i) / (1.0 - H(k, k)), 1e-10);
  for (int i = 0; i < 6; ++i) EXPECT_GT(r.loo_rms(i), r.residual_rms(i));
}

TEST(MatrixFit, ConditionNumberIsRatioOfExtremeSingularValuesOfL) {
  const auto cases = exact_cases(table_5_2(), known_C());
  Eigen::MatrixXd Lt, Ft;
  matrices(cases, Lt, Ft);
  // Independently: singular values are the square roots of LᵀL's eigenvalues.
  const Eigen::SelfAdjointEigenSolver<Matrix6> eig(Lt.transpose() * Lt);
  const double expected = std::sqrt(eig.eigenvalues()(5) / eig.eigenvalues()(0));
  EXPECT_NEAR(fit_calibration(cases).condition / expected, 1.0, 1e-9);
}

TEST(MatrixFit, CrossTalkIsIdentityForALinearBalanceAndCellShareFollowsK) {
  const auto r = fit_calibration(exact_cases(table_5_2(), known_C()));
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) EXPECT_NEAR(r.cross_talk(i, j), i == j ? 100.0 : 0.0, 1e-8);
  const Matrix6 K = known_C().inverse();
  for (int j = 0; j < 6; ++j)
    for (int i = 0; i < 6; ++i)
      EXPECT_NEAR(r.cell_share(i, j), 100.0 * K(i, j) / K.col(j).cwiseAbs().maxCoeff(), 1e-8);
}

TEST(MatrixFit, NonlinearBalanceShowsCrossTalk) {
  // Cell 4 also responds to Fx² (a rubbing flexure): no linear C can represent it, and the
  // calibrated balance's Fz, Mx, My then move with Fx: cross-talk must show it.
  auto cases = exact_cases(table_5_2(), known_C());
  for (auto& c : cases) c.readings(3) += 2e-3 * c.applied(0) * c.applied(0);
  const auto r = fit_calibration(cases);
  double off = 0;
  for (int i = 1; i < 6; ++i) off = std::max(off, std::abs(r.cross_talk(i, 0)));
  EXPECT_GT(off, 0.1);  // % of the primary; the linear balance above gives < 1e-8
}

TEST(MatrixFit, RefusesFewerThanSixCases) {
  auto cases = exact_cases(table_5_2(), known_C());
  cases.resize(5);
  EXPECT_THAT(refusal_message(cases), HasSubstr("at least 6 load cases"));
}

TEST(MatrixFit, RefusesANonFiniteReadingNamingTheCaseAndCell) {
  auto cases = exact_cases(table_5_2(), known_C());
  cases[4].readings(1) = std::nan("");
  EXPECT_THAT(refusal_message(cases), HasSubstr("case '2 10 lb': l2 is not a finite number"));
  cases = exact_cases(table_5_2(), known_C());
  cases[0].applied(5) = INFINITY;
  EXPECT_THAT(refusal_message(cases), HasSubstr("Mz is not a finite number"));
}

// Finite but absurd values used to give a NaN C with exit 0 (issue 18): each is refused at the
// cell that carries it, before any arithmetic can overflow.
TEST(MatrixFit, RefusesAReadingBeyondAnyLoadCellsOutput) {
  auto cases = exact_cases(table_5_2(), known_C());
  cases[4].readings(1) = 1e308;
  EXPECT_THAT(refusal_message(cases),
              HasSubstr("case '2 10 lb': l2 = 1e+308 V is beyond any load cell's output"));
}

TEST(MatrixFit, RefusesALoadBeyondAnyBalance) {
  auto cases = exact_cases(table_5_2(), known_C());
  cases[0].applied(0) = 1e200;
  EXPECT_THAT(refusal_message(cases), HasSubstr("Fx = 1e+200 is beyond any tunnel balance's load"));
}

TEST(MatrixFit, RefusesEveryValueScaledBy1e300) {
  auto cases = exact_cases(table_5_2(), known_C());
  for (auto& c : cases) {
    c.readings *= 1e300;
    c.applied *= 1e300;
  }
  EXPECT_THAT(refusal_message(cases), HasSubstr("beyond any load cell's output"));
}

// The bounds are not tight: a balance read in hundreds of volts with loads in the millions (say
// a big balance in N·mm) still calibrates to its own C.
TEST(MatrixFit, LargeButPlausibleScalesStillCalibrate) {
  auto cases = exact_cases(table_5_2(), known_C());
  for (auto& c : cases) {
    c.readings *= 100.0;  // the largest reading becomes a few hundred volts
    c.applied *= 1e3;
  }
  const CalibrationReport r = fit_calibration(cases);
  // Exact cases: C is known_C scaled by 1e3/100, to the QR's rounding (1e-10 of C's size).
  EXPECT_LT((r.C - 10.0 * known_C()).norm(), 1e-10 * (10.0 * known_C()).norm());
}

TEST(MatrixFit, AReportWithAnythingNotFiniteIsRefusedAndNamed) {
  std::mt19937_64 rng(7);
  const CalibrationReport good =
      fit_calibration(noisy_cases(exact_cases(table_5_2(), known_C()), rng, 0.02));
  EXPECT_FALSE(report_refusal(good).has_value());
  CalibrationReport bad = good;
  bad.C(2, 3) = std::nan("");
  EXPECT_THAT(report_refusal(bad).value_or(""), HasSubstr("the matrix C came out not finite"));
  bad = good;
  bad.residuals(5, 0) = INFINITY;
  EXPECT_THAT(report_refusal(bad).value_or(""), HasSubstr("the residuals came out not finite"));
  bad = good;
  bad.condition = INFINITY;
  EXPECT_THAT(report_refusal(bad).value_or(""), HasSubstr("condition number"));
}

TEST(MatrixFit, PureForcesAreRefusedNamingMxMyMz) {
  Schedule s = table_5_2();
  s.sequences.resize(3);  // sequences 1–3 of Table 5.2: Fx, Fy, Fz through the centre
  s.sequences.push_back(
      {"xy", Eigen::Vector3d(1, 1, 0).normalized(), Eigen::Vector3d::Zero(), {5, 10}, {}});
  EXPECT_THAT(refusal_message(exact_cases(s, known_C())), HasSubstr("Mx, My, Mz are never loaded"));
}

TEST(MatrixFit, RefusesAComponentNeverLoadedAlone) {
  Schedule s = table_5_2();
  s.sequences.erase(s.sequences.begin() + 4);  // without sequence 5 (Fx+Mz) …
  s.sequences.erase(s.sequences.begin() + 5);  // … and 7 (Fy+Mz): Mz is never loaded
  EXPECT_THAT(refusal_message(exact_cases(s, known_C())), HasSubstr("Mz is never loaded"));
}

TEST(MatrixFit, RefusesComponentsThatOnlyMoveTogether) {
  // Keep only sequences whose Fy always comes with Mz = 6·Fy (sequence 7).
  Schedule s = table_5_2();
  s.sequences = {s.sequences[0], s.sequences[2], s.sequences[3],
                 s.sequences[6], s.sequences[7], s.sequences[8]};
  EXPECT_THAT(refusal_message(exact_cases(s, known_C())),
              HasSubstr("Fy, Mz are never loaded independently"));
}

TEST(MatrixFit, RefusesADeadLoadCell) {
  auto cases = exact_cases(table_5_2(), known_C());
  for (auto& c : cases) c.readings(3) = 0.0;
  EXPECT_THAT(refusal_message(cases), HasSubstr("load cell l4 never responds"));
  EXPECT_TRUE(calibration_refusal(cases).has_value());
  EXPECT_FALSE(calibration_refusal(exact_cases(table_5_2(), known_C())).has_value());
}

TEST(MatrixFit, BalanceInSiScalesRowsByTheUnits) {
  const auto r = fit_calibration(exact_cases(table_5_2(), known_C()));
  const Balance b = balance_in_si(r, LoadUnits{"lb", "in"});
  EXPECT_NEAR(b.C(0, 2), known_C()(0, 2) * 4.4482216152605, 1e-9);
  EXPECT_NEAR(b.C(4, 2), known_C()(4, 2) * 4.4482216152605 * 0.0254, 1e-9);
}

}  // namespace
}  // namespace tl::calibration
