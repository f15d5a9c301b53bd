# tl_common: the few value types, error kinds and helpers that every module shares (header-only).
add_library(tl_common INTERFACE)
target_include_directories(tl_common INTERFACE ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/generated)
target_link_libraries(tl_common INTERFACE Eigen3::Eigen tl_toml)

# tl_toml: toml++ as a compiled library of our own (its implementation in one translation unit),
# not Debian's libtomlplusplus.so (the top CMakeLists.txt says why).
add_library(tl_toml STATIC toml_implementation.cpp)
target_compile_definitions(tl_toml PUBLIC TOML_HEADER_ONLY=0)
target_compile_features(tl_toml PUBLIC cxx_std_17)

# tl_sha256: the one hash (SHA-256 through Nettle), for the database and the calibration files.
# Nettle, not OpenSSL's libcrypto: loading libcrypto (21 000 relocations) cost every command
# about 2 ms of its start-up, Nettle 0.8 ms (empty programs linked with each, perf stat -r 20).
add_library(tl_sha256 STATIC sha256.cpp)
target_include_directories(tl_sha256 PRIVATE ${NETTLE_INCLUDE_DIRS})
target_link_libraries(tl_sha256 PUBLIC tl_common PRIVATE ${TL_NETTLE_ARCHIVE})

# tl_data_paths: where the examples/ tree is found from the executable (installed, or the source
# tree for a binary in its build tree). The source path is defined for this one file only, so
# that no other object depends on where the tree was checked out.
add_library(tl_data_paths STATIC data_paths.cpp)
target_link_libraries(tl_data_paths PUBLIC tl_common)
set_source_files_properties(data_paths.cpp PROPERTIES
  COMPILE_DEFINITIONS "TL_SOURCE_EXAMPLES=\"${PROJECT_SOURCE_DIR}/examples\"")
