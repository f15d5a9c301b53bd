// OpenBLAS opened at first use, its routines looked up, its buffers warmed; optionally ahead.
#include "model/biem/lapack.hpp"

#include "model/biem/system_matrix.hpp"

#include <dlfcn.h>
#include <future>
#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

#ifdef _OPENMP
#include <omp.h>
#endif

#ifndef TL_OPENBLAS_LIBRARY
#error "TL_OPENBLAS_LIBRARY: the path of OpenBLAS's shared library (model/CMakeLists.txt)"
#endif

namespace tl::model {
namespace {

template <typename F>
F* symbol(void* library, const char* name) {
  void* s = dlsym(library, name);
  if (s == nullptr)
    throw std::runtime_error(std::string("OpenBLAS at ") + TL_OPENBLAS_LIBRARY + " has no " +
                             name + "; reinstall libopenblas0-openmp");
  return reinterpret_cast<F*>(s);
}

// OpenBLAS touches its packing buffers on its first factorization in a process (about 450 page
// faults for a 480-unknown LU: 8 ms against 2.3 ms for the second, measured with a throw-away
// program at rest); one 512-unknown factorization on one thread pays that here, where
// load_lapack_ahead() puts it beside the input's reading, and the buffers are shared by every
// thread that calls OpenBLAS afterwards.
void warm(const Lapack& l) {
#ifdef _OPENMP
  // This thread's own setting, as the solver's LU below 1000 unknowns has it; restored after.
  const int threads = omp_get_max_threads();
  omp_set_num_threads(1);
#endif
  // Its own 2 MB in one huge page (a std::vector's would be 512 more page faults).
  const int n = 512;
  SystemMatrix a = SystemMatrix::Constant(n, n, 1.0);
  a.diagonal().setConstant(n);
  std::vector<int> pivots(n);
  int info = 0;
  l.dgetrf(&n, &n, a.data(), &n, pivots.data(), &info);
#ifdef _OPENMP
  omp_set_num_threads(threads);
#endif
}

Lapack load() {
  // RTLD_LAZY: of its thousands of functions only those called are bound; RTLD_LOCAL: nothing
  // else in the process resolves against it.
  void* library = dlopen(TL_OPENBLAS_LIBRARY, RTLD_LAZY | RTLD_LOCAL);
  if (library == nullptr) {
    const char* why = dlerror();
    throw std::runtime_error(std::string("cannot load OpenBLAS, which the panel code's solver needs (") +
                             (why != nullptr ? why : TL_OPENBLAS_LIBRARY) +
                             "); install the Debian package libopenblas0-openmp");
  }
  Lapack l;
  l.dgetrf = symbol<Lapack::Dgetrf>(library, "dgetrf_");
  l.dgetrs = symbol<Lapack::Dgetrs>(library, "dgetrs_");
  l.dgemm = symbol<Lapack::Dgemm>(library, "dgemm_");
  l.dgecon = symbol<Lapack::Dgecon>(library, "dgecon_");
  warm(l);
  return l;  // the library stays open for the life of the process
}

std::once_flag loaded;
Lapack routines;
std::mutex ahead_mutex;
std::future<void> ahead;  // its destructor, at exit, waits for a load still under way

}  // namespace

const Lapack& lapack() {
  std::call_once(loaded, [] { routines = load(); });
  return routines;
}

void load_lapack_ahead() {
  const std::lock_guard<std::mutex> lock(ahead_mutex);
  if (ahead.valid()) return;
  // A failure here is said again, with its message, by the solver's own call.
  ahead = std::async(std::launch::async, [] {
    try {
      lapack();
    } catch (const std::exception&) {
    }
  });
}

}  // namespace tl::model
