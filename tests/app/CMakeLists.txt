# The executables from the outside, as a person runs them: output, exit status, files.
tl_add_test(test_app
  SOURCES test_cmd_mesh.cpp test_cmd_predict.cpp test_cmd_calibrate.cpp test_cmd_db.cpp
  LIBS tl_test_support tl_calibration tl_db_fixtures nlohmann_json::nlohmann_json)
add_dependencies(test_app tunnellab)
if(TL_BUILD_GUI)
  tl_add_test(test_app_plot SOURCES test_cmd_plot.cpp
    LIBS tl_test_support tl_figures tl_ui tl_ui_run_fixture)
  add_dependencies(test_app_plot tunnellab tunnellab-plot)
endif()
add_test(NAME app.acquire_and_devices COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cmd_acquire_test.sh
  $<TARGET_FILE:tunnellab> ${PROJECT_SOURCE_DIR})
set_tests_properties(app.acquire_and_devices PROPERTIES LABELS unit)
# tunnellab starts without Qt, Qwt or libmpi (issue 14: they were most of its start-up); plot
# and MPI studies exec tunnellab-plot and tunnellab-mpi. ldd lists every library the loader
# would map, transitively. Nor OpenBLAS (opened when a command solves, model/biem/lapack.hpp)
# or OpenSSL's libcrypto (SHA-256 is Nettle's).
add_test(NAME app.tunnellab_loads_neither_qt_nor_mpi COMMAND bash -c
  "libs=$(ldd \"$1\") && echo \"$libs\" && ! grep -Eq 'libQt|libqwt|libmpi|libopenblas|libcrypto|libstdc|libsqlite|libnettle|libcomedi|libtomlplusplus' <<< \"$libs\""
  bash $<TARGET_FILE:tunnellab>)
set_tests_properties(app.tunnellab_loads_neither_qt_nor_mpi PROPERTIES LABELS unit)
