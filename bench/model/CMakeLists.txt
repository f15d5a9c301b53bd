# bench_biem: BIEM assembly, solve and post-processing times against panel count.
add_executable(bench_biem bench_biem.cpp)
target_link_libraries(bench_biem PRIVATE tl_model OpenMP::OpenMP_CXX)
target_compile_definitions(bench_biem PRIVATE TL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# bench_added_mass_accuracy: the sphere's added-mass error, one change of the mesh at a time.
add_executable(bench_added_mass_accuracy added_mass_accuracy.cpp)
target_link_libraries(bench_added_mass_accuracy PRIVATE tl_model tl_model_reference)
target_compile_definitions(bench_added_mass_accuracy PRIVATE TL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
