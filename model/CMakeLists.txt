# tl_model: the vehicle's geometry, its readers and writers, and the BIEM engine.
# geometry/ needs only common; io/ reads and writes geometry/; biem/ solves on a geometry/ mesh;
# prediction/ runs biem/ for a vehicle at a gap and pitch.
add_library(tl_model STATIC
  geometry/flat_panel.cpp
  geometry/mesh.cpp
  geometry/mesh_summary.cpp
  geometry/offsets.cpp
  geometry/panel_count.cpp
  geometry/panel_frame.cpp
  geometry/panelizer.cpp
  geometry/placement.cpp
  geometry/profile.cpp
  geometry/true_surface.cpp
  geometry/vehicle.cpp
  io/inp_reader.cpp
  io/list_directed.cpp
  io/mesh_export.cpp
  io/toml_vehicle.cpp
  io/vehicle_file.cpp
  biem/added_mass.cpp
  biem/bie_system.cpp
  biem/body_block.cpp
  biem/coefficients.cpp
  biem/far_field.cpp
  biem/images.cpp
  biem/influence.cpp
  biem/lapack.cpp
  biem/mirror_symmetry.cpp
  biem/openmp_policy.cpp
  biem/pressure_forces.cpp
  biem/row_product.cpp
  biem/solver.cpp
  biem/surface_velocity.cpp
  biem/system_matrix.cpp
  prediction/accuracy.cpp
  prediction/discretization_error.cpp
  prediction/sweep_error.cpp
  prediction/prediction.cpp
  prediction/sweep.cpp
  prediction/vehicle_prediction.cpp
)
target_link_libraries(tl_model PUBLIC tl_common Eigen3::Eigen tl_toml)
# OpenBLAS is opened at first use (biem/lapack.hpp says why), by the path of its SONAME beside
# the library pkg-config found: the OpenMP build's, which the package depends on.
get_filename_component(TL_OPENBLAS_DIR "${pkgcfg_lib_OPENBLAS_openblas}" DIRECTORY)
set(TL_OPENBLAS_LIBRARY "${TL_OPENBLAS_DIR}/libopenblas.so.0")
if(NOT EXISTS "${TL_OPENBLAS_LIBRARY}")
  message(FATAL_ERROR "OpenBLAS's run-time library ${TL_OPENBLAS_LIBRARY} is missing (libopenblas0-openmp)")
endif()
set_source_files_properties(biem/lapack.cpp PROPERTIES
  COMPILE_DEFINITIONS "TL_OPENBLAS_LIBRARY=\"${TL_OPENBLAS_LIBRARY}\"")
target_link_libraries(tl_model PRIVATE ${CMAKE_DL_LIBS})
if(OpenMP_CXX_FOUND)
  target_link_libraries(tl_model PUBLIC OpenMP::OpenMP_CXX)
  # After libgomp on every link line, so that its constructor runs before libgomp's
  # (biem/passive_openmp_wait.cpp says why; the test of `tunnellab` checks the order holds).
  add_library(tl_passive_openmp_wait SHARED biem/passive_openmp_wait.cpp)
  # Nothing calls it, so the linker must be told to keep it (--no-as-needed).
  target_link_libraries(tl_model PUBLIC "-Wl,--push-state,--no-as-needed" tl_passive_openmp_wait
                        "-Wl,--pop-state")
endif()
# The far-field loop is vectorized only when sqrt need not set errno (its argument is positive).
set_source_files_properties(biem/far_field.cpp PROPERTIES COMPILE_OPTIONS -fno-math-errno)
