// The passive OpenMP wait policy (set before libgomp starts) and the thread count a piece of work pays for.
#include "model/biem/openmp_policy.hpp"

#include <unistd.h>

#include <cstring>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace tl::model {

void add_passive_openmp_wait(int, char**, char** env) {
  // Runs before libc is fully initialized: no allocation, only a static copy of the pointers.
  static char policy[] = "OMP_WAIT_POLICY=PASSIVE";
  static char* with_policy[4096];
  int n = 0;
  for (; env[n] != nullptr; ++n)
    if (std::strncmp(env[n], "OMP_WAIT_POLICY=", 16) == 0) return;  // the user's choice
  if (n + 2 > 4096) return;  // an enormous environment: keep the default policy
  for (int i = 0; i < n; ++i) with_policy[i] = env[i];
  with_policy[n] = policy;
  with_policy[n + 1] = nullptr;
  environ = with_policy;
}

int threads_for(double work) {
#ifdef _OPENMP
  const int most = omp_get_max_threads();
  // 500 units of ~100 ns = 50 µs per thread beyond the first.
  const double worth = work / 500.0;
  return worth >= most ? most : worth >= 2.0 ? static_cast<int>(worth) : 1;
#else
  (void)work;
  return 1;
#endif
}

}  // namespace tl::model
