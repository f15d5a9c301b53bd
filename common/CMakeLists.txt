# tl_common: the few value types, error kinds and helpers that every module shares (header-only).
add_library(tl_common INTERFACE)
target_include_directories(tl_common INTERFACE ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/generated)
target_link_libraries(tl_common INTERFACE Eigen3::Eigen tomlplusplus::tomlplusplus)
