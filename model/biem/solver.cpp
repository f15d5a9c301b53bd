// The dense LU and GMRES strategies for the BIE system.
#include "model/biem/solver.hpp"

#include <Eigen/LU>
#include <cmath>
#include <sstream>
#include <unsupported/Eigen/IterativeSolvers>

#include "common/error.hpp"

namespace tl::model {
namespace {

void check_finite(const Eigen::MatrixXd& m, const char* what) {
  if (!m.allFinite())
    throw NumericalError(std::string("BIEM: the ") + what +
                         " contains NaN or infinity (a degenerate panel or a bad input)");
}

}  // namespace

double relative_residual(const Eigen::MatrixXd& a, const Eigen::MatrixXd& x,
                         const Eigen::MatrixXd& b) {
  double worst = 0.0;
  const Eigen::MatrixXd r = a * x - b;
  for (int c = 0; c < b.cols(); ++c) {
    const double nb = b.col(c).norm();
    const double nr = r.col(c).norm();
    worst = std::max(worst, nb > 0.0 ? nr / nb : nr);
  }
  return worst;
}

SolveResult DenseLuSolver::solve(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) const {
  check_finite(a, "influence matrix");
  check_finite(b, "right-hand side");
  const Eigen::PartialPivLU<Eigen::MatrixXd> lu(a);
  SolveResult out;
  out.rcond = lu.rcond();
  if (!(out.rcond >= min_rcond_)) {
    std::ostringstream s;
    s << "BIEM: the influence matrix is singular or ill-conditioned (reciprocal condition "
      << out.rcond << " < " << min_rcond_ << "); check the mesh for overlapping or "
      << "degenerate panels";
    throw NumericalError(s.str());
  }
  out.x = lu.solve(b);
  check_finite(out.x, "solution");
  out.residual = relative_residual(a, out.x, b);
  return out;
}

SolveResult GmresSolver::solve(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) const {
  check_finite(a, "influence matrix");
  check_finite(b, "right-hand side");
  Eigen::GMRES<Eigen::MatrixXd, Eigen::DiagonalPreconditioner<double>> gmres;
  gmres.setTolerance(tolerance_);
  gmres.setMaxIterations(max_iterations_);
  gmres.set_restart(std::min<int>(static_cast<int>(a.rows()), 100));
  gmres.compute(a);
  SolveResult out;
  out.x.resize(a.cols(), b.cols());
  for (int c = 0; c < b.cols(); ++c) {
    out.x.col(c) = gmres.solve(b.col(c));
    out.iterations = std::max(out.iterations, static_cast<int>(gmres.iterations()));
    if (gmres.info() != Eigen::Success) {
      std::ostringstream s;
      s << "BIEM: GMRES did not converge to " << tolerance_ << " in " << max_iterations_
        << " iterations (error " << gmres.error() << ")";
      throw NumericalError(s.str());
    }
  }
  check_finite(out.x, "solution");
  out.residual = relative_residual(a, out.x, b);
  return out;
}

std::shared_ptr<const LinearSolver> default_solver() {
  static const auto solver = std::make_shared<const DenseLuSolver>();
  return solver;
}

}  // namespace tl::model
