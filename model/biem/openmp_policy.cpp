// The thread count a piece of work pays for.
#include "model/biem/openmp_policy.hpp"

#ifdef _OPENMP
#include <omp.h>
#endif

namespace tl::model {

int threads_for(double work) {
#ifdef _OPENMP
  // Inside a team (solve_side_by_side's halves) the cores are taken: a nested team would only
  // share them.
  if (omp_in_parallel()) return 1;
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
