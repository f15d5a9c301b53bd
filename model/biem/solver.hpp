// Solving the dense BIE system: a pluggable strategy, dense LU by default, with its residual.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>

namespace tl::model {

struct SolveResult {
  Eigen::MatrixXd x;      // one column per right-hand side
  double residual = 0.0;  // max over columns of ||A x − b|| / ||b||
  double rcond = 0.0;     // reciprocal condition estimate (1-norm), when the strategy has one
  int iterations = 0;     // for iterative strategies
};

// A way of solving A x = B. Throws tl::NumericalError when it cannot give a trustworthy x
// (singular or ill-conditioned A, NaN anywhere, no convergence).
class LinearSolver {
 public:
  virtual ~LinearSolver() = default;
  virtual std::string name() const = 0;
  virtual SolveResult solve(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) const = 0;
};

// LAPACK's dgetrf/dgetrs (OpenBLAS, blocked and threaded), rcond from dgecon: O(N³), robust;
// the default. Refuses rcond below `min_rcond`.
class DenseLuSolver : public LinearSolver {
 public:
  explicit DenseLuSolver(double min_rcond = 1e-12) : min_rcond_(min_rcond) {}
  std::string name() const override { return "dense LU (partial pivoting)"; }
  SolveResult solve(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) const override;

 private:
  double min_rcond_;
};

// Eigen's GMRES with a diagonal preconditioner: O(N²) per iteration; the 2π I − D matrix of a
// closed body is well conditioned: 7 iterations to 1e-10 for a sphere at gap/D 0.1 with 400 or
// 1600 panels.
class GmresSolver : public LinearSolver {
 public:
  explicit GmresSolver(double tolerance = 1e-10, int max_iterations = 500)
      : tolerance_(tolerance), max_iterations_(max_iterations) {}
  std::string name() const override { return "GMRES (diagonal preconditioner)"; }
  SolveResult solve(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) const override;

 private:
  double tolerance_;
  int max_iterations_;
};

std::shared_ptr<const LinearSolver> default_solver();

// Relative residual ||A x − b|| / ||b||, the largest over the columns.
double relative_residual(const Eigen::MatrixXd& a, const Eigen::MatrixXd& x,
                         const Eigen::MatrixXd& b);

}  // namespace tl::model
