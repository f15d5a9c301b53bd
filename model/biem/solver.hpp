// Solving the dense BIE system: a pluggable strategy, dense LU by default, with its residual.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>

#include "model/biem/system_matrix.hpp"

namespace tl::model {


struct SolveResult {
  Eigen::MatrixXd x;      // one column per right-hand side
  double residual = 0.0;  // max over columns of ||A x − b|| / ||b||
  double rcond = 0.0;     // reciprocal condition estimate (∞-norm), when the strategy has one
  int iterations = 0;     // for iterative strategies
};

// A way of solving A x = B. Throws tl::NumericalError when it cannot give a trustworthy x
// (singular or ill-conditioned A, NaN anywhere, no convergence).
class LinearSolver {
 public:
  virtual ~LinearSolver() = default;
  virtual std::string name() const = 0;
  virtual SolveResult solve(const SystemMatrix& a, const Eigen::MatrixXd& b) const = 0;
};

// LAPACK's dgetrf/dgetrs (OpenBLAS, blocked and threaded), rcond from dgecon: O(N³), robust;
// the exact path (tests, bench_biem). Refuses rcond below `min_rcond`.
class DenseLuSolver : public LinearSolver {
 public:
  explicit DenseLuSolver(double min_rcond = 1e-12) : min_rcond_(min_rcond) {}
  std::string name() const override { return "dense LU (partial pivoting)"; }
  SolveResult solve(const SystemMatrix& a, const Eigen::MatrixXd& b) const override;

 private:
  double min_rcond_;
};

// Restarted GMRES with a diagonal preconditioner, all right-hand sides together (one pass over A
// per iteration for all of them): O(N² m) per iteration; the 2π I − D matrix of a closed body is
// well conditioned: 7 iterations to 1e-10 for a sphere at gap/D 0.1 with 400 or 1600 panels.
// Converged when every column's true relative residual ||A x − b|| / ||b|| is below the
// tolerance; otherwise, after max_iterations, a NumericalError naming the residual.
class GmresSolver : public LinearSolver {
 public:
  explicit GmresSolver(double tolerance = 1e-10, int max_iterations = 500)
      : tolerance_(tolerance), max_iterations_(max_iterations) {}
  std::string name() const override { return "GMRES (diagonal preconditioner, blocked over the right-hand sides)"; }
  SolveResult solve(const SystemMatrix& a, const Eigen::MatrixXd& b) const override;

 private:
  double tolerance_;
  int max_iterations_;
};

// LU below `gmres_from` unknowns, GMRES (1e-10) from there, for a caller who wants LU's
// condition estimate on small systems. GMRES's ~10 iterations of O(N² m) pass LU's O(N³) from
// 450 unknowns (1.6x at 450, 2.8-4.6x at 1035, 3.4-3.6x at 2450, at rest, bench_biem "half
// systems", the product row_product.hpp's), and below that a first LU in a process costs more
// than the solve: OpenBLAS's loading (6-7 ms) and first call (6-8 ms of page faults). A
// tolerance of 1e-10 changes Cs, Cm and the added mass by ~1e-11 relative (tested).
class SizedSolver : public LinearSolver {
 public:
  explicit SizedSolver(long gmres_from) : gmres_from_(gmres_from) {}
  std::string name() const override;
  SolveResult solve(const SystemMatrix& a, const Eigen::MatrixXd& b) const override;

 private:
  long gmres_from_;
  DenseLuSolver lu_;
  GmresSolver gmres_{1e-10, 100};
};

// GMRES (1e-10, at most 100 iterations) at every size: faster than LU from 450 unknowns, and
// never slower below, where LU would first load OpenBLAS (the reasons above). LU refuses an
// ill-conditioned system by its rcond; GMRES has none (rcond 0, "not estimated"), so a system
// that needs more than 100 iterations, ten times a well-conditioned one's, is refused instead.
std::shared_ptr<const LinearSolver> default_solver();

// The two independent systems of a mirrored mesh (its even and odd halves), solved side by side,
// one per core, when there are two: each solve's own threads would meet at every iteration's
// product, which at ~450 unknowns costs nearly what the second core gives (a 900-panel CSDL's
// two halves, repeated in one process: 1.5 ms side by side against 1.7 ms one after the other).
// The first failure is thrown after both have finished.
struct HalfSolutions {
  SolveResult even, odd;
};
HalfSolutions solve_side_by_side(const LinearSolver& solver, const SystemMatrix& even_a,
                                 const Eigen::MatrixXd& even_b, const SystemMatrix& odd_a,
                                 const Eigen::MatrixXd& odd_b);

// Relative residual ||A x − b|| / ||b||, the largest over the columns.
double relative_residual(const SystemMatrix& a, const Eigen::MatrixXd& x,
                         const Eigen::MatrixXd& b);

}  // namespace tl::model
