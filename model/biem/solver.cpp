// The dense LU and GMRES strategies for the BIE system.
#include "model/biem/solver.hpp"

#include <cmath>
#include <sstream>
#include <algorithm>
#include <exception>
#include <vector>

#include "common/error.hpp"
#include "model/biem/lapack.hpp"
#include "model/biem/row_product.hpp"
#include "model/biem/system_matrix.hpp"
#include "model/biem/openmp_policy.hpp"

#ifdef _OPENMP
#include <omp.h>
#endif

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

// 0 · x is 0 for every finite x and NaN for an infinity or a NaN, so the sum is 0 exactly when
// all are finite: one vectorized pass (Eigen's allFinite() was 4.7 % of bench_biem's profile).
template <typename Matrix>
void check_finite(const Matrix& m, const char* what) {
  if ((m.array() * 0.0).sum() != 0.0)
    throw NumericalError(std::string("BIEM: the ") + what +
                         " contains NaN or infinity (a degenerate panel or a bad input)");
}

}  // namespace

double relative_residual(const SystemMatrix& a, const Eigen::MatrixXd& x,
                         const Eigen::MatrixXd& b) {
  double worst = 0.0;
  Eigen::MatrixXd r;
  multiply(a, x, r);  // row_product.hpp: GMRES and the residual need no OpenBLAS
  r -= b;
  for (int c = 0; c < b.cols(); ++c) {
    const double nb = b.col(c).norm();
    const double nr = r.col(c).norm();
    worst = std::max(worst, nb > 0.0 ? nr / nb : nr);
  }
  return worst;
}

// The row-major A is handed to LAPACK as the column-major Aᵀ: dgetrf factorizes Aᵀ, dgetrs solves
// with its transpose ("T"), which is A x = b, and dgecon's 1-norm of Aᵀ is A's ∞-norm.
SolveResult DenseLuSolver::solve(const SystemMatrix& a, const Eigen::MatrixXd& b) const {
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
  SystemMatrix lu = a;  // its own huge-page storage, overwritten by the factors
  std::vector<int> pivots(static_cast<std::size_t>(n));
  int info = 0;
  lapack().dgetrf(&n, &n, lu.data(), &n, pivots.data(), &info);
  if (info == 0) {
    const double anorm = a.cwiseAbs().rowwise().sum().maxCoeff();
    std::vector<double> work(4 * static_cast<std::size_t>(n));
    std::vector<int> iwork(static_cast<std::size_t>(n));
    lapack().dgecon("1", &n, lu.data(), &n, &anorm, &out.rcond, work.data(), iwork.data(), &info, 1);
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
  lapack().dgetrs("T", &n, &nrhs, lu.data(), &n, pivots.data(), out.x.data(), &n, &info, 1);
  check_finite(out.x, "solution");
  out.residual = relative_residual(a, out.x, b);
  return out;
}

// Restarted GMRES (modified Gram–Schmidt, Givens rotations) run for all right-hand sides at once:
// each column has its own Krylov basis, but the product with A of all their newest vectors is
// one matrix–matrix product, which reads A once per iteration instead of once per column.
// Right-preconditioned by the diagonal (x = diag(A)⁻¹ y), so the residual it measures is A's.
SolveResult GmresSolver::solve(const SystemMatrix& a, const Eigen::MatrixXd& b) const {
  check_finite(a, "influence matrix");
  check_finite(b, "right-hand side");
  const Eigen::Index n = a.rows(), m = b.cols();
  SolveResult out;
  out.x.setZero(n, m);
  if (n == 0) return out;
  Eigen::VectorXd scale = a.diagonal();
  for (Eigen::Index i = 0; i < n; ++i) scale(i) = scale(i) != 0.0 ? 1.0 / scale(i) : 1.0;
  const int restart = static_cast<int>(std::min<Eigen::Index>(n, 60));
  const Eigen::VectorXd b_norm = b.colwise().norm().transpose();
  // A column below 1e-13 of the largest is the rounding of a zero (the even part of an odd mode
  // of a mirrored mesh, a body of revolution's roll: 1e-16 of the others), not a problem of its
  // own: it is answered by x = 0, its residual measured against the largest column. Iterated to
  // 1e-10 of itself, such noise kept every column active and set the iteration count.
  constexpr double noise_column = 1e-13;
  const double largest = b_norm.size() > 0 ? b_norm.maxCoeff() : 0.0;
  const Eigen::VectorXd reference =
      (b_norm.array() > noise_column * largest).select(b_norm, largest);
  Eigen::MatrixXd residual = b;
  std::vector<Eigen::MatrixXd> basis(static_cast<std::size_t>(m));  // n x (restart + 1) each
  std::vector<Eigen::MatrixXd> hess(static_cast<std::size_t>(m));   // (restart + 1) x restart
  std::vector<Eigen::VectorXd> g(static_cast<std::size_t>(m)), cs(g), sn(g);
  auto relative = [&](Eigen::Index c, double r) {
    return reference(c) > 0.0 ? r / reference(c) : r;
  };
  int done_iterations = 0;
  double worst = 0.0;
  for (;;) {
    // The columns still above the tolerance, by their true residual.
    std::vector<Eigen::Index> active;
    worst = 0.0;
    for (Eigen::Index c = 0; c < m; ++c) {
      const double r = relative(c, residual.col(c).norm());
      worst = std::max(worst, r);
      if (r > tolerance_) active.push_back(c);
    }
    if (active.empty()) break;
    if (done_iterations >= max_iterations_) {
      std::ostringstream msg;
      msg << "BIEM: GMRES did not converge to " << tolerance_ << " in " << max_iterations_
          << " iterations (relative residual " << worst << " at right-hand side "
          << active.front() << "); no answer is returned";
      throw NumericalError(msg.str());
    }
    for (const Eigen::Index c : active) {
      const auto k = static_cast<std::size_t>(c);
      const double beta = residual.col(c).norm();
      // Not zeroed: a column is written before it is read, and the ~10 of its 61 that a cycle
      // uses are all that are touched (zeroing all was 1.6 MB of page faults for 7 right-hand
      // sides at 480 unknowns: most of a 900-panel prediction's solve in a fresh process).
      basis[k].resize(n, restart + 1);
      basis[k].col(0) = residual.col(c) / beta;
      hess[k].setZero(restart + 1, restart);
      g[k].setZero(restart + 1);
      g[k](0) = beta;
      cs[k].setZero(restart);
      sn[k].setZero(restart);
    }
    const auto na = static_cast<Eigen::Index>(active.size());
    std::vector<int> steps(active.size(), 0);  // Krylov dimension reached per active column
    std::vector<bool> open(active.size(), true);
    Eigen::MatrixXd v(n, na), w(n, na);
    for (int j = 0; j < restart && done_iterations < max_iterations_; ++j) {
      bool any = false;
      for (Eigen::Index q = 0; q < na; ++q) {
        v.col(q) = scale.cwiseProduct(basis[static_cast<std::size_t>(active[q])].col(j));
        any = any || open[q];
      }
      if (!any) break;
      multiply(a, v, w);  // the one pass over A of this iteration
      ++done_iterations;
      for (Eigen::Index q = 0; q < na; ++q) {
        if (!open[q]) continue;
        const auto k = static_cast<std::size_t>(active[q]);
        Eigen::VectorXd x = w.col(q);
        for (int i = 0; i <= j; ++i) {
          hess[k](i, j) = basis[k].col(i).dot(x);
          x -= hess[k](i, j) * basis[k].col(i);
        }
        const double h_next = x.norm();
        hess[k](j + 1, j) = h_next;
        if (h_next > 0.0) basis[k].col(j + 1) = x / h_next;
        for (int i = 0; i < j; ++i) {  // the earlier rotations, then a new one for this column
          const double t = cs[k](i) * hess[k](i, j) + sn[k](i) * hess[k](i + 1, j);
          hess[k](i + 1, j) = -sn[k](i) * hess[k](i, j) + cs[k](i) * hess[k](i + 1, j);
          hess[k](i, j) = t;
        }
        const double r = std::hypot(hess[k](j, j), hess[k](j + 1, j));
        cs[k](j) = hess[k](j, j) / r;
        sn[k](j) = hess[k](j + 1, j) / r;
        hess[k](j, j) = r;
        hess[k](j + 1, j) = 0.0;
        g[k](j + 1) = -sn[k](j) * g[k](j);
        g[k](j) = cs[k](j) * g[k](j);
        steps[static_cast<std::size_t>(q)] = j + 1;
        // The estimate of the residual; a quarter of the tolerance so that the true residual,
        // checked after the update, is below it without another cycle.
        if (relative(active[q], std::abs(g[k](j + 1))) <= 0.25 * tolerance_ || h_next == 0.0)
          open[q] = false;
      }
    }
    for (Eigen::Index q = 0; q < na; ++q) {
      const auto k = static_cast<std::size_t>(active[q]);
      const int s_q = steps[static_cast<std::size_t>(q)];
      if (s_q == 0) continue;
      const Eigen::VectorXd y =
          hess[k].topLeftCorner(s_q, s_q).triangularView<Eigen::Upper>().solve(g[k].head(s_q));
      out.x.col(active[q]) += scale.cwiseProduct(basis[k].leftCols(s_q) * y);
    }
    out.iterations = done_iterations;
    multiply(a, out.x, residual);
    residual = b - residual;
  }
  check_finite(out.x, "solution");
  out.residual = worst;
  return out;
}

HalfSolutions solve_side_by_side(const LinearSolver& solver, const SystemMatrix& even_a,
                                 const Eigen::MatrixXd& even_b, const SystemMatrix& odd_a,
                                 const Eigen::MatrixXd& odd_b) {
  HalfSolutions out;
  std::exception_ptr failed[2];
  // Both halves' products together must be worth a second thread; inside the team,
  // threads_for gives each one thread.
  const int threads =
      std::min(2, threads_for(product_work(even_a, even_b) + product_work(odd_a, odd_b)));
#pragma omp parallel for num_threads(threads) schedule(static, 1)
  for (int half = 0; half < 2; ++half) {
    try {
      if (half == 0)
        out.even = solver.solve(even_a, even_b);
      else
        out.odd = solver.solve(odd_a, odd_b);
    } catch (...) {
      failed[half] = std::current_exception();
    }
  }
  for (const std::exception_ptr& e : failed)
    if (e) std::rethrow_exception(e);
  return out;
}

std::string SizedSolver::name() const {
  std::ostringstream s;
  s << lu_.name() << " below " << gmres_from_ << " unknowns, " << gmres_.name() << " from there";
  return s.str();
}

SolveResult SizedSolver::solve(const SystemMatrix& a, const Eigen::MatrixXd& b) const {
  return a.rows() >= gmres_from_ ? gmres_.solve(a, b) : lu_.solve(a, b);
}

std::shared_ptr<const LinearSolver> default_solver() {
  static const auto solver = std::make_shared<const GmresSolver>(1e-10, 100);
  return solver;
}

}  // namespace tl::model
