// Handing a study over to tunnellab-mpi when an MPI launcher started tunnellab.
#pragma once

#include <unistd.h>

#include <string>

#include "app/exec_sibling.hpp"
#include "study/study_run.hpp"

namespace tl::app {

// Under mpirun or srun (study::launched_by_mpi), replaces this process by tunnellab-mpi from the
// same folder with the same arguments: the same pid, so the launcher keeps its rank. Returns
// when not launched by MPI, when this is tunnellab-mpi already, or when there is none (the
// study then runs here, or refuses a many-rank launch: study::run_study_request).
inline void exec_mpi_runner_if_launched() {
  if (study::distributed_runner_installed() || !study::launched_by_mpi()) return;
  const std::string runner = sibling_program("tunnellab-mpi");
  if (runner.empty() || access(runner.c_str(), X_OK) != 0) return;
  exec_with_same_arguments(runner);  // returns only on failure: then run here
}

}  // namespace tl::app
