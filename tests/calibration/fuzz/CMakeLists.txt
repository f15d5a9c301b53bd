# libFuzzer targets for the calibration readers (clang only; ./run fuzz runs every fuzz_*).
# The calibration sources are compiled into each target so that they are instrumented too.
set(TL_FUZZ_CALIBRATION_SOURCES
  cases_csv.cpp calibration_file.cpp legacy_checksum.cpp load_case.cpp matrix_fit.cpp
  schedule.cpp)
list(TRANSFORM TL_FUZZ_CALIBRATION_SOURCES PREPEND ${PROJECT_SOURCE_DIR}/calibration/)

foreach(target fuzz_cases_csv fuzz_schedule fuzz_calibration_file)
  add_executable(${target} ${target}.cpp ${TL_FUZZ_CALIBRATION_SOURCES})
  tl_fuzz_target(${target})
  target_compile_definitions(${target} PRIVATE TL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_libraries(${target} PRIVATE tl_common tl_sha256 Eigen3::Eigen
    tl_toml nlohmann_json::nlohmann_json)
endforeach()
