// The row-by-row product of the BIE matrix with a few vectors, cloned for AVX2/FMA.
#include "model/biem/row_product.hpp"

#include "model/biem/openmp_policy.hpp"

#ifdef _OPENMP
#include <omp.h>
#endif

namespace tl::model {
namespace {

// As far_field.cpp: the build is baseline x86-64, the loader picks the x86-64-v3 clone where
// the CPU has AVX2 and FMA.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define TL_PRODUCT_CLONES __attribute__((target_clones("arch=x86-64-v3", "default")))
#else
#define TL_PRODUCT_CLONES
#endif

// Row i of a dotted with C columns of v at once: C independent sums, so that the vector
// additions do not wait on each other (one sum at a time ran at a third of the memory's speed).
template <int C>
inline void dot_row(const double* row, long n, const double* x, long x_rows, double* out,
                    long out_rows) {
  const double* x0 = x;
  const double* x1 = x + (C > 1 ? x_rows : 0);
  const double* x2 = x + (C > 2 ? 2 * x_rows : 0);
  const double* x3 = x + (C > 3 ? 3 * x_rows : 0);
  double s0 = 0.0, s1 = 0.0, s2 = 0.0, s3 = 0.0;
#pragma omp simd reduction(+ : s0, s1, s2, s3)
  for (long j = 0; j < n; ++j) {
    const double r = row[j];
    s0 += r * x0[j];
    if constexpr (C > 1) s1 += r * x1[j];
    if constexpr (C > 2) s2 += r * x2[j];
    if constexpr (C > 3) s3 += r * x3[j];
  }
  out[0] = s0;
  if constexpr (C > 1) out[out_rows] = s1;
  if constexpr (C > 2) out[2 * out_rows] = s2;
  if constexpr (C > 3) out[3 * out_rows] = s3;
}

// Rows [begin, end) of w = a v: a is n_cols wide, row-major; v and w column-major.
TL_PRODUCT_CLONES
void product_rows(const double* a, long n_cols, const double* v, long v_rows, long m,
                  double* w, long w_rows, long begin, long end) {
  for (long i = begin; i < end; ++i) {
    const double* row = a + i * n_cols;
    long c = 0;
    for (; c + 4 <= m; c += 4)
      dot_row<4>(row, n_cols, v + c * v_rows, v_rows, w + i + c * w_rows, w_rows);
    switch (m - c) {
      case 3: dot_row<3>(row, n_cols, v + c * v_rows, v_rows, w + i + c * w_rows, w_rows); break;
      case 2: dot_row<2>(row, n_cols, v + c * v_rows, v_rows, w + i + c * w_rows, w_rows); break;
      case 1: dot_row<1>(row, n_cols, v + c * v_rows, v_rows, w + i + c * w_rows, w_rows); break;
      default: break;
    }
  }
}

}  // namespace

void multiply(const SystemMatrix& a, const Eigen::MatrixXd& v, Eigen::MatrixXd& w) {
  const long n = a.rows(), k = a.cols(), m = v.cols();
  w.resize(n, m);
  const double* pa = a.data();
  const double* pv = v.data();
  double* pw = w.data();
  // Whole blocks of rows per thread, each reading its own part of a once; a multiply-add is
  // about a three-hundredth of threads_for's 100 ns unit.
  const int threads = threads_for(static_cast<double>(n) * static_cast<double>(k) * m / 300.0);
#pragma omp parallel num_threads(threads)
  {
#ifdef _OPENMP
    const long t = omp_get_thread_num(), nt = omp_get_num_threads();
#else
    const long t = 0, nt = 1;
#endif
    product_rows(pa, k, pv, k, m, pw, n, n * t / nt, n * (t + 1) / nt);
  }
}

}  // namespace tl::model
