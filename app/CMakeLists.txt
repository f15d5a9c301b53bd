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
)
# Compiled once for every program that has them (each is a CLI11-heavy translation unit, and
# compiling them once per program was minutes of a cold CI build): the command line and its
# help, in tunnellab, tunnellab-mpi and tunnellab-plot; the commands that run studies, in
# tunnellab and tunnellab-mpi alike.
add_library(tl_cli_core OBJECT command_line.cpp help_text.cpp)
target_link_libraries(tl_cli_core PUBLIC tl_common CLI11::CLI11)
add_library(tl_study_commands OBJECT cmd_study.cpp cmd_sweep.cpp study_report.cpp)
target_link_libraries(tl_study_commands PUBLIC tl_cli_core tl_model tl_study
  nlohmann_json::nlohmann_json)
add_executable(tunnellab main.cpp ${TL_COMMAND_SOURCES})
target_link_libraries(tunnellab PRIVATE tl_cli_core tl_study_commands tl_common tl_model
  tl_calibration tl_daq tl_db tl_session tl_study CLI11::CLI11 nlohmann_json::nlohmann_json)
# libstdc++ and libgcc linked in: loading libstdc++.so was 1.5 ms of every command's start-up
# (the top CMakeLists.txt). Only here: the programs that load Qt or libmpi share their
# libstdc++.so, and two copies in one process must not meet.
target_link_options(tunnellab PRIVATE -static-libstdc++ -static-libgcc)

# tunnellab-mpi: study and sweep on MPI ranks. tunnellab execs it under mpirun or srun, so that
# libmpi (and the libraries it loads) never slows tunnellab's own start-up (issue 14).
if(TARGET tl_study_mpi)
  add_executable(tunnellab-mpi mpi_main.cpp)
  target_link_libraries(tunnellab-mpi PRIVATE tl_cli_core tl_study_commands tl_study_mpi
    CLI11::CLI11)
  # `tunnellab study` finds it beside itself: build it whenever tunnellab is built.
  add_dependencies(tunnellab tunnellab-mpi)
endif()

if(TL_BUILD_GUI)
  # `tunnellab plot` draws with the same Qwt figures as the window, in tunnellab-plot: tunnellab
  # parses the command and execs it (plot_exec.cpp), so that it never loads Qt itself.
  add_library(tl_plot_command OBJECT cmd_plot.cpp)
  target_link_libraries(tl_plot_command PUBLIC tl_cli_core tl_db tl_study)
  target_sources(tunnellab PRIVATE plot_exec.cpp)
  target_link_libraries(tunnellab PRIVATE tl_plot_command)
  add_executable(tunnellab-plot plot_main.cpp plot_draw.cpp)
  target_link_libraries(tunnellab-plot PRIVATE tl_cli_core tl_plot_command tl_ui tl_db tl_study
    CLI11::CLI11)
  add_dependencies(tunnellab tunnellab-plot)
  add_executable(tunnellab-gui gui_main.cpp)
  target_link_libraries(tunnellab-gui PRIVATE tl_ui)
endif()
