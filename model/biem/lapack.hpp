// The LAPACK routines the dense LU calls, from OpenBLAS opened when first needed.
#pragma once

#include <cstddef>

namespace tl::model {

// OpenBLAS (its OpenMP build) is opened with dlopen, not linked: loading and initializing it
// costs a process 6–7 ms (16 000 relocations, its buffers mapped), and every command paid it at
// start-up, while only the dense LU (DenseLuSolver: the exact path, a caller who asks for LU)
// uses it; the default solver, GMRES, has its own product (row_product.hpp).
// Fortran calling convention: every argument by address, string lengths at the end.
struct Lapack {
  using Dgetrf = void(const int* m, const int* n, double* a, const int* lda, int* ipiv,
                      int* info);
  using Dgetrs = void(const char* trans, const int* n, const int* nrhs, const double* a,
                      const int* lda, const int* ipiv, double* b, const int* ldb, int* info,
                      std::size_t trans_len);
  using Dgecon = void(const char* norm, const int* n, const double* a, const int* lda,
                      const double* anorm, double* rcond, double* work, int* iwork, int* info,
                      std::size_t norm_len);
  Dgetrf* dgetrf = nullptr;  // LU with partial pivoting
  Dgetrs* dgetrs = nullptr;  // its solve
  Dgecon* dgecon = nullptr;  // the condition estimate of a factorized matrix
};

// The routines, OpenBLAS opened on the first call (once per process; a caller on another
// thread waits for it). Throws std::runtime_error naming the library and the package to install
// when it cannot be loaded.
const Lapack& lapack();

}  // namespace tl::model
