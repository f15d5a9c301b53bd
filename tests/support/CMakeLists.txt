# tl_test_support: what every suite that drives an executable or a file shares.
add_library(tl_test_support STATIC command.cpp)
target_link_libraries(tl_test_support PUBLIC tl_common)
target_compile_definitions(tl_test_support PRIVATE TL_BINARY_DIR="${PROJECT_BINARY_DIR}")
