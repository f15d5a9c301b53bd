# The executables from the outside, as a person runs them: output, exit status, files.
tl_add_test(test_app
  SOURCES test_cmd_mesh.cpp test_cmd_predict.cpp test_cmd_calibrate.cpp test_cmd_db.cpp
  LIBS tl_test_support tl_calibration tl_db_fixtures nlohmann_json::nlohmann_json)
add_dependencies(test_app tunnellab)
if(TL_BUILD_GUI)
  tl_add_test(test_app_plot SOURCES test_cmd_plot.cpp
    LIBS tl_test_support tl_figures tl_ui tl_ui_run_fixture)
  add_dependencies(test_app_plot tunnellab)
endif()
add_test(NAME app.acquire_and_devices COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cmd_acquire_test.sh
  $<TARGET_FILE:tunnellab> ${PROJECT_SOURCE_DIR})
set_tests_properties(app.acquire_and_devices PROPERTIES LABELS unit)
