// The dense LU and GMRES strategies for the BIE system.
#include "model/biem/solver.hpp"

#include <cmath>
#include <sstream>
#include <unsupported/Eigen/IterativeSolvers>
#include <vector>

#include "common/error.hpp"
#include "model/biem/openmp_policy.hpp"

#ifdef _OPENMP
#include <omp.h>
#endif

// LAPACK (OpenBLAS on Debian): LU with partial pivoting, its solve, and the 1-norm condition
// estimate of the factorized matrix (Fortran calling convention).
extern "C" {
void dgetrf_(const int* m, const int* n, double* a, const int* lda, int* ipiv, int* info);
void dgetrs_(const char* trans, const int* n, const int* nrhs, const double* a, const int* lda,
             const int* ipiv, double* b, const int* ldb, int* info, std::size_t trans_len);
void dgecon_(const char* norm, const int* n, const double* a, const int* lda, const double* anorm,
             double* rcond, double* work, int* iwork, int* info, std::size_t norm_len);
}

namespace tl::model {
namespace {

// OpenBLAS (its OpenMP build) takes as many threads as the calling thread's nthreads ICV; below
// ~1000 unknowns its many barriers cost more than a second core gives (a 450-unknown LU is
// ~10 ms on one core), so one thread there. Restores the setting when done.
class LuThreads {
 public:
  explicit LuThreads(int n) {
#ifdef _OPENMP
    saved_ = omp_get_max_threads();
    omp_set_num_threads(n >= 1000 ? saved_ : 1);
#else
    (void)n;
#endif
  }
  ~LuThreads() {
#ifdef _OPENMP
    omp_set_num_threads(saved_);
#endif
  }
  LuThreads(const LuThreads&) = delete;
  LuThreads& operator=(const LuThreads&) = delete;

 private:
  int saved_ = 1;
};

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
  const int n = static_cast<int>(a.rows()), nrhs = static_cast<int>(b.cols());
  SolveResult out;
  if (n == 0) {  // an empty half (a mesh with no odd unknowns): nothing to solve
    out.x.resize(0, b.cols());
    out.rcond = 1.0;
    return out;
  }
  const LuThreads threads(n);
  Eigen::MatrixXd lu = a;
  std::vector<int> pivots(static_cast<std::size_t>(n));
  int info = 0;
  dgetrf_(&n, &n, lu.data(), &n, pivots.data(), &info);
  if (info == 0) {
    const double anorm = a.cwiseAbs().colwise().sum().maxCoeff();
    std::vector<double> work(4 * static_cast<std::size_t>(n));
    std::vector<int> iwork(static_cast<std::size_t>(n));
    dgecon_("1", &n, lu.data(), &n, &anorm, &out.rcond, work.data(), iwork.data(), &info, 1);
  }
  // info > 0 from dgetrf: an exactly zero pivot, rcond 0.
  if (!(out.rcond >= min_rcond_)) {
    std::ostringstream s;
    s << "BIEM: the influence matrix is singular or ill-conditioned (reciprocal condition "
      << out.rcond << " < " << min_rcond_ << "); check the mesh for overlapping or "
      << "degenerate panels";
    throw NumericalError(s.str());
  }
  out.x = b;
  dgetrs_("N", &n, &nrhs, lu.data(), &n, pivots.data(), out.x.data(), &n, &info, 1);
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
        << " iterations (relative residual " << gmres.error() << " at right-hand side " << c
        << "); no answer is returned";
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
