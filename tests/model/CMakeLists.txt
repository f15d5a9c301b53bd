# model/ suites, one per sub-folder. The default BIEM suite keeps to meshes of <= ~900 panels;
# the convergence studies are the separate heavy executable.

# The independent references (exact series, closed forms, the method of fundamental solutions)
# that the panel code and its error estimate are judged against: test-only, no tl_model code.
add_library(tl_model_reference STATIC
  reference/quadrature.cpp reference/lamb.cpp reference/sphere_wall.cpp reference/mfs_spheroid.cpp)
target_link_libraries(tl_model_reference PUBLIC Eigen3::Eigen)
target_include_directories(tl_model_reference PUBLIC ${PROJECT_SOURCE_DIR})

tl_add_test(test_model_geometry
  SOURCES geometry/test_spline.cpp geometry/test_panel_frame.cpp geometry/test_panel_count.cpp
          geometry/test_section_angles.cpp geometry/test_mesh_convergence.cpp
          geometry/test_panelizer.cpp
  LIBS tl_model tl_test_support)
tl_add_test(test_model_io
  SOURCES io/test_inp_reader.cpp io/test_toml_vehicle.cpp io/test_mesh_export.cpp
  LIBS tl_model tl_test_support)
tl_add_test(test_model_biem
  SOURCES biem/test_influence.cpp biem/test_sphere.cpp biem/test_spheroid.cpp biem/test_wall.cpp
          biem/test_surface_velocity.cpp biem/test_wall_vehicles.cpp biem/test_mirror_symmetry.cpp
          biem/test_far_field.cpp biem/test_accuracy.cpp biem/test_pressure_forces.cpp
          biem/test_system_matrix.cpp
  LIBS tl_model tl_model_reference tl_test_support)
tl_add_test(test_model_prediction SOURCES prediction/test_prediction.cpp prediction/test_sweep_reuse.cpp
  prediction/test_discretization_error.cpp
  LIBS tl_model tl_model_reference tl_test_support)
tl_add_test(test_model_biem_heavy SOURCES biem/test_biem_convergence_heavy.cpp LIBS tl_model tl_model_reference
  LABELS heavy)

if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  add_subdirectory(io/fuzz)
endif()

tl_add_test(test_model_reference SOURCES reference/test_references.cpp LIBS tl_model_reference)
tl_add_test(test_model_reference_heavy SOURCES reference/test_references_heavy.cpp
  LIBS tl_model_reference LABELS heavy)
tl_add_test(test_model_accuracy_heavy
  SOURCES biem/test_accuracy_diagnosis_heavy.cpp biem/test_accuracy_heavy.cpp
  LIBS tl_model tl_model_reference LABELS heavy)
tl_add_test(test_model_prediction_heavy SOURCES prediction/test_discretization_error_heavy.cpp
  prediction/test_error_parts_heavy.cpp
  LIBS tl_model tl_model_reference LABELS heavy)
