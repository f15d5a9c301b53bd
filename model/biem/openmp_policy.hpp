// The engine's OpenMP threads on a shared machine: a passive wait policy, and threads only where
// the work pays for them.
#pragma once

namespace tl::model {

// libgomp reads OMP_WAIT_POLICY once, in its constructor, before main() runs; its default spins
// at every barrier, which on a machine whose cores are busy with other processes turns each of
// the LU's barriers into a lost time slice (measured: a 900-panel prediction 0.9 s instead of
// 0.3 s at load average 7). An executable includes TL_PASSIVE_OPENMP_WAIT once, at namespace
// scope in its main file: an ELF .preinit_array entry, which glibc runs before any shared
// library's constructor, hands libgomp an environment with OMP_WAIT_POLICY=PASSIVE added unless
// the user set it (the process's own environment is left as it was). Checked by
// tests/app/test_openmp_policy.sh through OMP_DISPLAY_ENV.
void add_passive_openmp_wait(int argc, char** argv, char** env);
#define TL_PASSIVE_OPENMP_WAIT                                                    \
  __attribute__((section(".preinit_array"), used)) void (*tl_passive_openmp_wait)( \
      int, char**, char**) = tl::model::add_passive_openmp_wait

// The number of threads worth starting for `work` units of about 100 ns each: one below ~50 µs
// of work per extra thread (starting and joining a team costs a few µs; on a loaded machine a
// barrier can cost a time slice), else all of omp_get_max_threads().
int threads_for(double work);

}  // namespace tl::model
