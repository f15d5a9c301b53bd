# The executables: wiring only. Each cmd_*.cpp holds one subcommand and registers itself.
set(TL_COMMAND_SOURCES
  cmd_acquire.cpp
  cmd_calibrate.cpp
  cmd_db.cpp
  cmd_devices.cpp
  cmd_export.cpp
  cmd_mesh.cpp
  cmd_predict.cpp
  cmd_record.cpp
  cmd_reprocess.cpp
  cmd_study.cpp
  cmd_sweep.cpp
)
# The commands that run studies, in tunnellab and in tunnellab-mpi alike.
set(TL_STUDY_COMMAND_SOURCES cmd_study.cpp cmd_sweep.cpp study_report.cpp help_text.cpp)
add_executable(tunnellab main.cpp command_line.cpp help_text.cpp study_report.cpp ${TL_COMMAND_SOURCES})
target_link_libraries(tunnellab PRIVATE tl_common tl_model tl_calibration tl_daq tl_db tl_session
  tl_study CLI11::CLI11 nlohmann_json::nlohmann_json)

# tunnellab-mpi: study and sweep on MPI ranks. tunnellab execs it under mpirun or srun, so that
# libmpi (and the libraries it loads) never slows tunnellab's own start-up (issue 14).
if(TARGET tl_study_mpi)
  add_executable(tunnellab-mpi mpi_main.cpp command_line.cpp ${TL_STUDY_COMMAND_SOURCES})
  target_link_libraries(tunnellab-mpi PRIVATE tl_study_mpi CLI11::CLI11)
  # `tunnellab study` finds it beside itself: build it whenever tunnellab is built.
  add_dependencies(tunnellab tunnellab-mpi)
endif()

if(TL_BUILD_GUI)
  # `tunnellab plot` draws with the same Qwt figures as the window, in tunnellab-plot: tunnellab
  # parses the command and execs it (plot_exec.cpp), so that it never loads Qt itself.
  target_sources(tunnellab PRIVATE cmd_plot.cpp plot_exec.cpp)
  add_executable(tunnellab-plot plot_main.cpp command_line.cpp help_text.cpp cmd_plot.cpp
    plot_draw.cpp)
  target_link_libraries(tunnellab-plot PRIVATE tl_ui tl_db tl_study CLI11::CLI11)
  add_dependencies(tunnellab tunnellab-plot)
  add_executable(tunnellab-gui gui_main.cpp)
  target_link_libraries(tunnellab-gui PRIVATE tl_ui)
endif()
