# tl_session: tunnel sessions for the command line and the GUI alike (no Qt here): scripts, the
# rig, the run configuration, acquire -> reduce -> store -> predict, reprocessing, export.
add_library(tl_session STATIC
  calibration_session.cpp
  clipping.cpp
  crossflow.cpp
  export_table.cpp
  lab_units.cpp
  measurement_session.cpp
  mock_loads.cpp
  point_reduction.cpp
  prediction_curves.cpp
  predictor.cpp
  records.cpp
  reprocess.cpp
  rig.cpp
  run_configuration.cpp
  run_session.cpp
  script.cpp
  session.cpp
  session_context.cpp
  session_run.cpp
  tare_session.cpp
  tunnel.cpp
  zero_drift.cpp
)
target_link_libraries(tl_session PUBLIC tl_common tl_model tl_calibration tl_daq tl_db
  nlohmann_json::nlohmann_json)
