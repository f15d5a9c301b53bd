// The LAPACK and BLAS routines the solver calls, from OpenBLAS loaded when first needed.
#pragma once

#include <cstddef>

namespace tl::model {

// OpenBLAS (its OpenMP build) is opened with dlopen, not linked: loading and initializing it
// costs a process 6–7 ms (16 000 relocations, its buffers mapped), and its first factorization
// another 6–8 ms of page faults in its packing buffers; every command paid the first, and one
// 900-panel `tunnellab predict`, whose goal is 25 ms in all, paid both on its critical path.
// Fortran calling convention: every argument by address, string lengths at the end.
struct Lapack {
  using Dgetrf = void(const int* m, const int* n, double* a, const int* lda, int* ipiv,
                      int* info);
  using Dgetrs = void(const char* trans, const int* n, const int* nrhs, const double* a,
                      const int* lda, const int* ipiv, double* b, const int* ldb, int* info,
                      std::size_t trans_len);
  using Dgemm = void(const char* transa, const char* transb, const int* m, const int* n,
                     const int* k, const double* alpha, const double* a, const int* lda,
                     const double* b, const int* ldb, const double* beta, double* c,
                     const int* ldc, std::size_t transa_len, std::size_t transb_len);
  using Dgecon = void(const char* norm, const int* n, const double* a, const int* lda,
                      const double* anorm, double* rcond, double* work, int* iwork, int* info,
                      std::size_t norm_len);
  Dgetrf* dgetrf = nullptr;  // LU with partial pivoting
  Dgetrs* dgetrs = nullptr;  // its solve
  Dgemm* dgemm = nullptr;    // matrix product
  Dgecon* dgecon = nullptr;  // the condition estimate of a factorized matrix
};

// The routines, OpenBLAS loaded and warmed on the first call (once per process; a caller on
// another thread waits for it). Throws std::runtime_error naming the library and the package
// to install when it cannot be loaded.
const Lapack& lapack();

// Starts lapack() on a thread of its own and returns at once, so that a command that will solve
// loads and warms OpenBLAS while it reads its input and meshes. Calling it again, or after
// lapack(), does nothing.
void load_lapack_ahead();

}  // namespace tl::model
