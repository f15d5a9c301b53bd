# tl_session: tunnel sessions for the command line and the GUI alike (no Qt here): scripts, the
# rig, the run configuration, acquire -> reduce -> store -> predict, reprocessing, export.
add_library(tl_session STATIC
  crossflow.cpp
  export_table.cpp
  predictor.cpp
  records.cpp
  reprocess.cpp
  rig.cpp
  script.cpp
  session.cpp
  tunnel.cpp
)
target_link_libraries(tl_session PUBLIC tl_common tl_model tl_calibration tl_daq tl_db
  nlohmann_json::nlohmann_json)
