// The row-by-row product of the BIE matrix with a few vectors, cloned for AVX2/FMA.
#include "model/biem/row_product.hpp"

#include "model/biem/openmp_policy.hpp"

#ifdef _OPENMP
#include <omp.h>
#endif

namespace tl::model {
namespace {

// As far_field.cpp: the build is baseline x86-64, the loader picks the x86-64-v4 or v3 clone
// where the CPU has AVX-512 or AVX2 and FMA.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define TL_PRODUCT_CLONES \
  __attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")))
#else
#define TL_PRODUCT_CLONES
#endif

// Rows i and i + 1 of a dotted with C columns of v at once: 2 C independent sums, so that the
// multiply-adds (4 cycles each) do not wait on each other, and each load of v serves two rows.
// One row at a time (C sums) waited on the adder: a 450-unknown, 7-column product ran at a
// quarter of the core's rate. Always inlined, so that each clone of product_rows compiles it for
// its own target (called, it was one baseline copy, SSE2 without FMA, in the AVX2 clone too).
template <int R, int C>
[[gnu::always_inline]] inline void dot_rows(const double* row, long n, const double* x,
                                            long x_rows, double* out, long out_rows) {
  static_assert(R == 1 || R == 2);
  const double* r0 = row;
  const double* r1 = row + (R > 1 ? n : 0);
  const double* x0 = x;
  const double* x1 = x + (C > 1 ? x_rows : 0);
  const double* x2 = x + (C > 2 ? 2 * x_rows : 0);
  const double* x3 = x + (C > 3 ? 3 * x_rows : 0);
  double s00 = 0.0, s01 = 0.0, s02 = 0.0, s03 = 0.0;
  double s10 = 0.0, s11 = 0.0, s12 = 0.0, s13 = 0.0;
#pragma omp simd reduction(+ : s00, s01, s02, s03, s10, s11, s12, s13)
  for (long j = 0; j < n; ++j) {
    const double a0 = r0[j];
    const double a1 = R > 1 ? r1[j] : 0.0;
    s00 += a0 * x0[j];
    if constexpr (R > 1) s10 += a1 * x0[j];
    if constexpr (C > 1) {
      s01 += a0 * x1[j];
      if constexpr (R > 1) s11 += a1 * x1[j];
    }
    if constexpr (C > 2) {
      s02 += a0 * x2[j];
      if constexpr (R > 1) s12 += a1 * x2[j];
    }
    if constexpr (C > 3) {
      s03 += a0 * x3[j];
      if constexpr (R > 1) s13 += a1 * x3[j];
    }
  }
  const double s0[4] = {s00, s01, s02, s03}, s1[4] = {s10, s11, s12, s13};
  for (int c = 0; c < C; ++c) {
    out[c * out_rows] = s0[c];
    if constexpr (R > 1) out[c * out_rows + 1] = s1[c];
  }
}

// R rows from `row` times all m columns of v, four at a time, then the rest.
template <int R>
[[gnu::always_inline]] inline void rows_times_columns(const double* row, long n_cols,
                                                      const double* v, long v_rows, long m,
                                                      double* w, long w_rows) {
  long c = 0;
  for (; c + 4 <= m; c += 4)
    dot_rows<R, 4>(row, n_cols, v + c * v_rows, v_rows, w + c * w_rows, w_rows);
  switch (m - c) {
    case 3: dot_rows<R, 3>(row, n_cols, v + c * v_rows, v_rows, w + c * w_rows, w_rows); break;
    case 2: dot_rows<R, 2>(row, n_cols, v + c * v_rows, v_rows, w + c * w_rows, w_rows); break;
    case 1: dot_rows<R, 1>(row, n_cols, v + c * v_rows, v_rows, w + c * w_rows, w_rows); break;
    default: break;
  }
}

// Rows [begin, end) of w = a v: a is n_cols wide, row-major; v and w column-major.
TL_PRODUCT_CLONES
void product_rows(const double* a, long n_cols, const double* v, long v_rows, long m,
                  double* w, long w_rows, long begin, long end) {
  long i = begin;
  for (; i + 2 <= end; i += 2)
    rows_times_columns<2>(a + i * n_cols, n_cols, v, v_rows, m, w + i, w_rows);
  if (i < end) rows_times_columns<1>(a + i * n_cols, n_cols, v, v_rows, m, w + i, w_rows);
}

}  // namespace

double product_work(const SystemMatrix& a, const Eigen::MatrixXd& v) {
  return static_cast<double>(a.rows()) * static_cast<double>(a.cols()) *
         static_cast<double>(v.cols()) / 300.0;
}

void multiply(const SystemMatrix& a, const Eigen::MatrixXd& v, Eigen::MatrixXd& w) {
  const long n = a.rows(), k = a.cols(), m = v.cols();
  w.resize(n, m);
  const double* pa = a.data();
  const double* pv = v.data();
  double* pw = w.data();
  // Whole blocks of rows per thread, each reading its own part of a once.
  const int threads = threads_for(product_work(a, v));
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
