# tl_calibration: load-case schedules, the least-squares matrix C, corrections, reduction.
add_library(tl_calibration STATIC
  load_case.cpp
  schedule.cpp
  matrix_fit.cpp
  calibration_file.cpp
  legacy_checksum.cpp
  report_text.cpp
  cases_csv.cpp
  corrections.cpp
  dynamometer.cpp
  reduction.cpp
  uncertainty_budget.cpp)
target_link_libraries(tl_calibration PUBLIC tl_common Eigen3::Eigen tl_toml
  nlohmann_json::nlohmann_json PRIVATE tl_sha256)
