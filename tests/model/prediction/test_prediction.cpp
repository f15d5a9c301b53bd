// predict()'s contract: bad input and untrustworthy numbers give clear errors, never NaN results.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <utility>
#include <vector>

#include "common/error.hpp"
#include "model/biem/coefficients.hpp"
#include "model/prediction/prediction.hpp"
#include "model/biem/solver.hpp"
#include "model/prediction/sweep.hpp"
#include "tests/model/spheroid_mesh.hpp"

namespace tl::model {
namespace {

using Eigen::Vector3d;
using testing::sphere_mesh;
constexpr double kPi = std::numbers::pi;

PredictOptions options() {
  PredictOptions o;
  o.reference = {kPi * 0.25, 1.0};
  return o;
}

TEST(Predict, RejectsZeroOrNegativeSpeedAndDensity) {
  const Mesh mesh = sphere_mesh(0.5, 8, 8);
  Flow f;
  f.velocity = Vector3d::Zero();
  EXPECT_THROW(predict(mesh, f, options()), InputError);
  f.velocity = Vector3d(std::numeric_limits<double>::quiet_NaN(), 0, 0);
  EXPECT_THROW(predict(mesh, f, options()), InputError);
  f = Flow{};
  f.density = 0.0;
  EXPECT_THROW(predict(mesh, f, options()), InputError);
  f.density = -1000.0;
  EXPECT_THROW(predict(mesh, f, options()), InputError);
  PredictOptions o = options();
  o.reference.frontal_area = 0.0;
  EXPECT_THROW(predict(mesh, Flow{}, o), InputError);
}

TEST(Predict, RejectsAStreamTowardsTheWallButTakesOneAcrossTheBody) {
  const Mesh near_wall = sphere_mesh(0.5, 12, 12, 1.0);  // gap/D 0.5
  Flow towards;
  towards.velocity = Vector3d(1, 0, 0.1);
  try {
    predict(near_wall, towards, options());
    FAIL() << "a stream through the wall was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "velocity");
  }
  EXPECT_NO_THROW(predict(sphere_mesh(0.5, 12, 12), towards, options()));  // no wall: any stream
  // Parallel to the wall but along y: the images hold as well. A sphere does not care which
  // way the stream runs parallel to the wall, so Cs must match the x stream's; the meshes
  // differ (poles on the x axis), so within the 576-panel discretization error (2-3 %, the
  // sphere-suction table of docs/biem.md).
  const Mesh m = sphere_mesh(0.5, 24, 24, 1.0);
  Flow along_y;
  along_y.velocity = Vector3d(0, 1, 0);
  const Prediction px = predict(m, Flow{}, options());
  const Prediction py = predict(m, along_y, options());
  EXPECT_GT(py.coefficients.cs, 0.0);
  EXPECT_NEAR(py.coefficients.cs / px.coefficients.cs, 1.0, 0.05);
  EXPECT_LT(std::abs(py.coefficients.cy), 1e-3);  // no side force on a sphere
}

TEST(Predict, RefusesAMeshTooLargeForMemoryBeforeAssembling) {
  // The dense matrix and its LU copy: 16 N^2 bytes, 130 GB for 90000 panels.
  EXPECT_NEAR(dense_solve_bytes(90000, 7) / 1.296e11, 1.0, 1e-3);
  // The two mirror halves, (N/2)² each, and LU's copy of one of them (no source matrices):
  // 24 (N/2)² bytes, 3/8 of the full system's; 10000 panels 0.6 GB.
  EXPECT_NEAR(dense_solve_bytes(90000, 7, true) / 0.486e11, 1.0, 2e-3);  // + O(N) per panel
  EXPECT_LT(dense_solve_bytes(10000, 7, true), 0.61e9);
  EXPECT_GT(available_memory().bytes, 0.0);    // sysconf knows this machine's memory
  const Mesh mesh = sphere_mesh(0.5, 20, 20);  // 400 panels: 2.6 MB dense, 0.3 MB the rest
  PredictOptions o = options();
  o.memory_limit = 1e6;
  try {
    predict(mesh, Flow{}, o);
    FAIL() << "400 panels fitted in 1 MB";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "panels");
    const std::string what = e.what();
    EXPECT_NE(what.find("400 panels need about 0.0029 GB"), std::string::npos) << what;
    EXPECT_NE(what.find("the limit given is 0.001 GB"), std::string::npos) << what;
    EXPECT_NE(what.find("use fewer panels"), std::string::npos) << what;
  }
  o.memory_limit = 1e7;
  EXPECT_NO_THROW(predict(mesh, Flow{}, o));
}

TEST(Predict, RejectsAWallThatTouchesOrCutsTheBodyNamingTheGap) {
  try {
    predict(sphere_mesh(0.5, 8, 8, 0.4), Flow{}, options());
    FAIL() << "a wall inside the body was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "height");
    EXPECT_NE(std::string(e.what()).find("gap"), std::string::npos) << e.what();
  }
  EXPECT_THROW(predict(sphere_mesh(0.5, 8, 8, 0.5), Flow{}, options()), InputError);  // touching
}

// gap/D 1e-9 used to give Cs 0.166 at 8x20 and 0.342 at 16x40 as a normal prediction (issue 18).
TEST(Predict, RefusesAGapTheNearestPanelsCannotResolveSayingWhatWould) {
  for (const auto& [nt, nx] : {std::pair{8, 20}, std::pair{16, 40}}) {
    try {
      predict(sphere_mesh(0.5, nt, nx, 0.5 + 1e-9), Flow{}, options());
      FAIL() << "a gap of 1e-9 D was predicted at " << nt << "x" << nx;
    } catch (const InputError& e) {
      EXPECT_EQ(e.field(), "height");
      EXPECT_NE(std::string(e.what()).find("cannot resolve the flow in the gap"), std::string::npos)
          << e.what();
      EXPECT_NE(std::string(e.what()).find("use a larger gap"), std::string::npos) << e.what();
    }
  }
  // A gap of a few hundredths of the sphere's panel size names the mesh that would resolve it.
  try {
    predict(sphere_mesh(0.5, 8, 20, 0.5 + 2e-3), Flow{}, options());
    FAIL() << "a gap of 2e-3 D was predicted at 8x20";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("use about "), std::string::npos) << e.what();
  }
  // gap/D 0.05, the smallest the accuracy goals ask for, is predicted even on this coarse mesh.
  EXPECT_NO_THROW(predict(sphere_mesh(0.5, 8, 20, 0.55), Flow{}, options()));
}

TEST(Predict, RejectsEmptyOrNonFiniteMeshes) {
  EXPECT_THROW(predict(Mesh{}, Flow{}, options()), InputError);
  const Mesh sphere = sphere_mesh(0.5, 8, 8);
  const auto with = [&](std::vector<Panel> panels) {
    return Mesh(sphere.nt(), sphere.nx(), std::move(panels), sphere.pivot(), sphere.wall_height());
  };
  std::vector<Panel> bad = sphere.panels();
  bad[5].corners[2].x() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(predict(with(bad), Flow{}, options()), InputError);
  std::vector<Panel> flat = sphere.panels();
  flat[3].area = 0.0;
  EXPECT_THROW(predict(with(flat), Flow{}, options()), InputError);
}

TEST(Solver, SingularOrNonFiniteSystemsAreNumericalErrorsNotNaN) {
  Eigen::MatrixXd a = Eigen::MatrixXd::Identity(4, 4);
  a.row(2) = a.row(1);  // singular
  const Eigen::MatrixXd b = Eigen::MatrixXd::Ones(4, 1);
  EXPECT_THROW(DenseLuSolver().solve(a, b), NumericalError);
  Eigen::MatrixXd nan = Eigen::MatrixXd::Identity(4, 4);
  nan(0, 3) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(DenseLuSolver().solve(nan, b), NumericalError);
  EXPECT_THROW(GmresSolver().solve(nan, b), NumericalError);
  Eigen::MatrixXd ill = Eigen::MatrixXd::Identity(4, 4);
  ill(3, 3) = 1e-15;  // rcond ~1e-15: the answer would be noise
  EXPECT_THROW(DenseLuSolver().solve(ill, b), NumericalError);
}

TEST(Solver, GmresThatDoesNotConvergeSaysSoWithItsResidualAndReturnsNothing) {
  // A non-normal system GMRES cannot solve in 2 iterations to 1e-12 (a shifted cyclic shift:
  // its Krylov space needs all 40 directions).
  const int n = 40;
  Eigen::MatrixXd a = Eigen::MatrixXd::Identity(n, n);
  for (int i = 0; i < n; ++i) a(i, (i + 1) % n) = 0.99;
  Eigen::MatrixXd b = Eigen::MatrixXd::Ones(n, 1);
  b(0, 0) = 4.0;
  try {
    GmresSolver(1e-12, 2).solve(a, b);
    FAIL() << "an unconverged GMRES returned an answer";
  } catch (const NumericalError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("did not converge"), std::string::npos) << what;
    EXPECT_NE(what.find("relative residual"), std::string::npos) << what;
  }
}

TEST(Solver, GmresAgreesWithLuOnTheBieSystem) {
  const Mesh mesh = sphere_mesh(0.5, 12, 12, 0.8);
  PredictOptions lu = options(), gm = options();
  gm.solver = std::make_shared<GmresSolver>(1e-12);
  const Prediction a = predict(mesh, Flow{}, lu), b = predict(mesh, Flow{}, gm);
  // Both solve the same system to ~1e-12 relative: the potentials agree to that order.
  EXPECT_LT((a.phi - b.phi).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT(b.residual, 1e-11);
  EXPECT_NEAR(a.coefficients.cs, b.coefficients.cs, 1e-8);
}

TEST(Solver, DefaultGmresAndSizedSolverGiveLusAnswer) {
  // The default solver's GMRES (1e-10) against LU on a sphere near the wall (rcond 0: not
  // estimated), and a SizedSolver that takes LU below its threshold (rcond > 0) and GMRES from
  // it. A residual of 1e-10 on a second-kind system (condition ~10) moves φ and the integrals
  // of it by ~1e-9 at most; 1e-8 leaves a margin and is still four orders below the 1e-4 the
  // issue allows an approximation.
  const Mesh mesh = sphere_mesh(0.5, 12, 12, 0.8);
  PredictOptions lu = options(), gm = options(), sized_lu = options(), sized_gm = options();
  lu.solver = std::make_shared<DenseLuSolver>();
  sized_lu.solver = std::make_shared<SizedSolver>(1000000);
  sized_gm.solver = std::make_shared<SizedSolver>(0);
  const Prediction a = predict(mesh, Flow{}, lu), b = predict(mesh, Flow{}, gm);
  EXPECT_EQ(b.rcond, 0.0);
  EXPECT_GT(predict(mesh, Flow{}, sized_lu).rcond, 0.01);
  EXPECT_EQ(predict(mesh, Flow{}, sized_gm).rcond, 0.0);
  EXPECT_LT(b.residual, 1e-10);
  const double scale = std::abs(a.coefficients.cs) + std::abs(a.coefficients.cm);
  EXPECT_LT(std::abs(a.coefficients.cs - b.coefficients.cs), 1e-8 * scale);
  EXPECT_LT(std::abs(a.coefficients.cm - b.coefficients.cm), 1e-8 * scale);
  EXPECT_LT((a.added_mass - b.added_mass).norm(), 1e-8 * a.added_mass.norm());
}

TEST(Solver, GmresAnswersARoundingNoiseColumnByZeroAndSolvesSmallRealOnes) {
  // A well-conditioned nonsymmetric system and three columns: one of order 1, one of 1e-16 of
  // it (the even part of an odd mode: rounding of a zero), one of 1e-9 of it (small but real).
  const int n = 60;
  Eigen::MatrixXd dense = 0.02 * Eigen::MatrixXd::Random(n, n);
  dense.diagonal().array() += 2.0;
  const SystemMatrix a = dense;
  Eigen::MatrixXd b(n, 3);
  b.col(0) = Eigen::VectorXd::Random(n);
  b.col(1) = 1e-16 * Eigen::VectorXd::Random(n);
  b.col(2) = 1e-9 * Eigen::VectorXd::Random(n);
  const SolveResult g = GmresSolver(1e-10, 100).solve(a, b);
  const Eigen::MatrixXd x = dense.partialPivLu().solve(b);
  EXPECT_EQ(g.x.col(1).cwiseAbs().maxCoeff(), 0.0);  // not iterated: exactly zero
  // The others to GMRES's 1e-10 of each column's own size (condition ~1: the error is of
  // the residual's order); the small one is not held to the largest column's scale.
  EXPECT_LT((g.x.col(0) - x.col(0)).norm(), 1e-9 * x.col(0).norm());
  EXPECT_LT((g.x.col(2) - x.col(2)).norm(), 1e-9 * x.col(2).norm());
  // The residual it reports stays below the tolerance: the noise column's, ~1e-16, is
  // measured against the largest column.
  EXPECT_LT(g.residual, 1e-10);
}

TEST(Solver, HalvesSolvedSideBySideEqualEachSolvedAloneAndAFailureIsThrown) {
  // 200 unknowns and 4 columns a half: enough work for solve_side_by_side to take two threads.
  const int n = 200;
  Eigen::MatrixXd even = 0.005 * Eigen::MatrixXd::Random(n, n), odd = even.transpose();
  even.diagonal().array() += 2.0;
  odd.diagonal().array() += 3.0;
  const Eigen::MatrixXd b = Eigen::MatrixXd::Random(n, 4);
  const GmresSolver gmres(1e-10, 100);
  const HalfSolutions both = solve_side_by_side(gmres, even, b, odd, b);
  // Each half on its own thread runs the same arithmetic as alone: equal to the last bit.
  EXPECT_EQ(both.even.x, gmres.solve(even, b).x);
  EXPECT_EQ(both.odd.x, gmres.solve(odd, b).x);
  Eigen::MatrixXd broken = odd;
  broken(3, 7) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(solve_side_by_side(gmres, even, b, broken, b), NumericalError);
}

TEST(Coefficients, SignsFollowTheLabConventions) {
  // A force towards the wall (−z) is suction; a positive My (about +y) lifts the bow.
  const Coefficients c =
      coefficients(Vector3d(1.0, 2.0, -3.0), Vector3d(0.0, 4.0, 0.0), 2.0, 1000.0, {0.5, 2.0});
  const double q = 0.5 * 1000.0 * 4.0 * 0.5;
  EXPECT_DOUBLE_EQ(c.cs, 3.0 / q);
  EXPECT_DOUBLE_EQ(c.cz, -3.0 / q);
  EXPECT_DOUBLE_EQ(c.cx, 1.0 / q);
  EXPECT_DOUBLE_EQ(c.cy, 2.0 / q);
  EXPECT_DOUBLE_EQ(c.cm, 4.0 / (q * 2.0));
}

TEST(Predict, ReportsTimingsResidualAndFiniteResults) {
  const Prediction p = predict(sphere_mesh(0.5, 10, 10, 0.9), Flow{}, options());
  EXPECT_EQ(p.panels, 100);
  EXPECT_GT(p.timing.assemble, 0.0);
  EXPECT_GT(p.timing.solve, 0.0);
  EXPECT_GT(p.timing.post, 0.0);
  EXPECT_LT(p.residual, 1e-10);  // the default GMRES stops below 1e-10 of each right-hand side
  EXPECT_EQ(p.rcond, 0.0);       // not estimated by GMRES
  PredictOptions lu = options();
  lu.solver = std::make_shared<DenseLuSolver>();
  const Prediction q = predict(sphere_mesh(0.5, 10, 10, 0.9), Flow{}, lu);
  EXPECT_LT(q.residual, 1e-12);  // direct LU: rounding level
  EXPECT_GT(q.rcond, 0.01);      // the second-kind system is well conditioned
  EXPECT_TRUE(p.added_mass.allFinite());
  EXPECT_LT((p.added_mass - p.added_mass.transpose()).norm(), 1e-9 * p.added_mass.norm());
}

TEST(Sweep, RunsEveryCombinationPitchMajorAndReportsProgress) {
  const auto grid = sweep_grid({0.0, 5.0}, {0.5, 1.0, 2.0});
  ASSERT_EQ(grid.size(), 6u);
  EXPECT_EQ(grid[1].pitch_deg, 0.0);
  EXPECT_EQ(grid[1].gap_over_d, 1.0);
  EXPECT_EQ(grid[3].pitch_deg, 5.0);
  int calls = 0;
  PredictOptions o = options();
  o.added_mass = false;
  const auto rows = sweep(
      grid, [](const SweepCase& c) { return sphere_mesh(0.5, 8, 8, 0.5 + c.gap_over_d); }, Flow{},
      o,
      [&](int done, int total) {
        ++calls;
        EXPECT_EQ(total, 6);
        EXPECT_EQ(done, calls);
      });
  EXPECT_EQ(calls, 6);
  ASSERT_EQ(rows.size(), 6u);
  // Suction falls with the gap (the same mesh at each gap).
  EXPECT_GT(rows[0].coefficients.cs, rows[1].coefficients.cs);
  EXPECT_GT(rows[1].coefficients.cs, rows[2].coefficients.cs);
}

}  // namespace
}  // namespace tl::model
