// OpenBLAS opened at first use and its LAPACK routines looked up.
#include "model/biem/lapack.hpp"

#include <dlfcn.h>

#include <mutex>
#include <stdexcept>
#include <string>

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

Lapack load() {
  // RTLD_LAZY: of its thousands of functions only those called are bound; RTLD_LOCAL: nothing
  // else in the process resolves against it.
  void* library = dlopen(TL_OPENBLAS_LIBRARY, RTLD_LAZY | RTLD_LOCAL);
  if (library == nullptr) {
    const char* why = dlerror();
    throw std::runtime_error(std::string("cannot load OpenBLAS, which the dense LU needs (") +
                             (why != nullptr ? why : TL_OPENBLAS_LIBRARY) +
                             "); install the Debian package libopenblas0-openmp");
  }
  Lapack l;
  l.dgetrf = symbol<Lapack::Dgetrf>(library, "dgetrf_");
  l.dgetrs = symbol<Lapack::Dgetrs>(library, "dgetrs_");
  l.dgecon = symbol<Lapack::Dgecon>(library, "dgecon_");
  return l;  // the library stays open for the life of the process
}

std::once_flag loaded;
Lapack routines;

}  // namespace

const Lapack& lapack() {
  std::call_once(loaded, [] { routines = load(); });
  return routines;
}

}  // namespace tl::model
