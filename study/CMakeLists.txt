# tl_study: design studies (study files, their cases, the run into the notebook), above session/.
# tl_study_mpi: the MPI runner, linked only into tunnellab-mpi (app/), built when MPI is found.
add_library(tl_study STATIC
  case_solver.cpp
  study_cases.cpp
  study_file.cpp
  study_run.cpp
  study_table.cpp
)
target_link_libraries(tl_study PUBLIC tl_common tl_sha256 tl_model tl_db tl_session
  nlohmann_json::nlohmann_json tl_toml)

if(MPI_CXX_FOUND)
  add_library(tl_study_mpi STATIC study_mpi.cpp)
  # MPI's C interface only (MPI::MPI_C would do; FindMPI's CXX component gives the same libmpi).
  target_link_libraries(tl_study_mpi PUBLIC tl_study MPI::MPI_CXX)
endif()
