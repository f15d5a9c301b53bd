# bench_biem: BIEM assembly, solve and post-processing times against panel count.
add_executable(bench_biem bench_biem.cpp)
target_link_libraries(bench_biem PRIVATE tl_model OpenMP::OpenMP_CXX)
target_compile_definitions(bench_biem PRIVATE TL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
