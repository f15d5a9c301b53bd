// libtl_passive_openmp_wait.so: OMP_WAIT_POLICY=PASSIVE, unless the user chose, before libgomp.
//
// libgomp reads the policy once, in its own constructor; without it, each thread that waits
// spins for 300000 rounds (GOMP_SPINCOUNT) after every parallel region and at every barrier,
// which on a machine whose cores are busy with other processes costs the time slices its partner
// needs (measured: a 2025-panel sphere's solve 0.6-0.85 s spinning, 0.2 s passive, and the
// 84-case sweep 8.3 s against 4.5 s, at load average 9). An ELF .preinit_array entry cannot do
// this: glibc's own initialization afterwards resets `environ` to the stack's array. A shared
// library's constructor runs after libc's and, when the library comes after libgomp in the
// executable's DT_NEEDED list, before libgomp's (glibc initializes a list's
// later entries first, each after its dependencies): model/CMakeLists.txt links it so, into
// everything that links tl_model, and tests/app/test_cmd_predict.cpp checks the spin count libgomp
// ends up with. OpenBLAS, opened later (biem/lapack.hpp), takes its threads from that libgomp.
// The setting stays in the environment, so a child process waits passively too.
#include <cstdlib>

namespace {

__attribute__((constructor)) void set_passive_openmp_wait() {
  setenv("OMP_WAIT_POLICY", "PASSIVE", /*overwrite=*/0);
}

}  // namespace
