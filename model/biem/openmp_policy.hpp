// The engine's OpenMP threads on a shared machine: a passive wait policy, and threads only where
// the work pays for them.
#pragma once

namespace tl::model {

// The passive wait itself is set by libtl_passive_openmp_wait.so (passive_openmp_wait.cpp),
// which everything linking tl_model loads: it must run before libgomp's constructor.

// The number of threads worth starting for `work` units of about 100 ns each: one below ~50 µs
// of work per extra thread (starting and joining a team costs a few µs; on a loaded machine a
// barrier can cost a time slice), else all of omp_get_max_threads(); one inside a parallel
// region.
int threads_for(double work);

}  // namespace tl::model
