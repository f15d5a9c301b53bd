# End-to-end: the tunnellab executable driven as a person (or a crash) would drive it.
add_test(NAME e2e.record_killed_keeps_every_point
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/record_kill.sh $<TARGET_FILE:tunnellab> ${PROJECT_SOURCE_DIR})
add_test(NAME e2e.record_stops_on_a_closed_terminal_or_pipe
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/record_hangup.sh $<TARGET_FILE:tunnellab> ${PROJECT_SOURCE_DIR})
add_test(NAME e2e.read_only_notebook_is_read_leaving_nothing_behind
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/read_only_notebook.sh $<TARGET_FILE:tunnellab> ${PROJECT_SOURCE_DIR})
add_test(NAME e2e.session_script_errors_name_line_and_key
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/script_errors.sh $<TARGET_FILE:tunnellab> ${PROJECT_SOURCE_DIR})
add_test(NAME e2e.reprocess_with_the_same_calibration_gives_the_same_coefficients
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/reprocess_same.sh $<TARGET_FILE:tunnellab> ${PROJECT_SOURCE_DIR})
add_test(NAME e2e.every_help_page_has_examples_that_work
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/help_examples.sh $<TARGET_FILE:tunnellab> ${PROJECT_SOURCE_DIR})
add_test(NAME e2e.calibration_and_tare_killed_are_continued_by_the_next_record
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/session_resume.sh $<TARGET_FILE:tunnellab> ${PROJECT_SOURCE_DIR})
add_test(NAME e2e.a_run_whose_load_cells_clip_is_flagged_and_stopped
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/record_clipped.sh $<TARGET_FILE:tunnellab> ${PROJECT_SOURCE_DIR})
set_tests_properties(e2e.calibration_and_tare_killed_are_continued_by_the_next_record
  e2e.a_run_whose_load_cells_clip_is_flagged_and_stopped
  PROPERTIES LABELS "e2e" TIMEOUT 600)
set_tests_properties(e2e.record_killed_keeps_every_point e2e.record_stops_on_a_closed_terminal_or_pipe
  e2e.read_only_notebook_is_read_leaving_nothing_behind e2e.session_script_errors_name_line_and_key
  e2e.reprocess_with_the_same_calibration_gives_the_same_coefficients
  e2e.every_help_page_has_examples_that_work
  PROPERTIES LABELS "e2e" TIMEOUT 600)
add_test(NAME e2e.the_rig_files_units_are_spoken_by_every_command
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/lab_units.sh $<TARGET_FILE:tunnellab> ${PROJECT_SOURCE_DIR})
set_tests_properties(e2e.the_rig_files_units_are_spoken_by_every_command
  PROPERTIES LABELS "e2e" TIMEOUT 600)
add_test(NAME e2e.mock_faults_from_the_rig_file_are_met_as_in_the_tunnel
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/rehearse_faults.sh $<TARGET_FILE:tunnellab> ${PROJECT_SOURCE_DIR})
set_tests_properties(e2e.mock_faults_from_the_rig_file_are_met_as_in_the_tunnel
  PROPERTIES LABELS "e2e" TIMEOUT 600)
add_test(NAME e2e.full_disk_loses_nothing_and_leaves_no_half_made_notebook
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/full_disk.sh $<TARGET_FILE:tunnellab> ${PROJECT_SOURCE_DIR})
set_tests_properties(e2e.full_disk_loses_nothing_and_leaves_no_half_made_notebook
  PROPERTIES LABELS "e2e" TIMEOUT 600 SKIP_RETURN_CODE 77)
if(TL_BUILD_GUI)
  add_test(NAME e2e.gui_offscreen_records_a_session_and_shows_it
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/gui_offscreen.sh $<TARGET_FILE:tunnellab-gui> ${PROJECT_SOURCE_DIR})
  set_tests_properties(e2e.gui_offscreen_records_a_session_and_shows_it
    PROPERTIES LABELS "e2e" TIMEOUT 600)
  # On its own X server (Xvfb): a scripted user at the keyboard. TL_GUI_SHOTS=docs/img (from the
  # source tree) writes the screenshots docs/gui.md shows. 60-80 s on the shared 2-core machine
  # (29 wizard prompts, a 5 s real-time point): heavy, so `./run test` skips it; `ctest -L gui`
  # runs it.
  add_test(NAME e2e.gui_used_by_keyboard_on_an_x_server
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/gui_xvfb.sh $<TARGET_FILE:tunnellab-gui>
      $<TARGET_FILE:tunnellab> ${PROJECT_SOURCE_DIR})
  set_tests_properties(e2e.gui_used_by_keyboard_on_an_x_server
    PROPERTIES LABELS "e2e;gui;heavy" TIMEOUT 300)
endif()
# Studies end to end: one process against MPI ranks, a rank killed mid-study, bad input and bad
# launches. Each takes a few seconds (12-48 cases at 8x16 panels).
foreach(t study_mpi study_kill study_errors)
  add_test(NAME e2e.${t} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/${t}.sh $<TARGET_FILE:tunnellab> ${PROJECT_SOURCE_DIR})
endforeach()
set_tests_properties(e2e.study_errors PROPERTIES LABELS "e2e" TIMEOUT 300)
if(TARGET tunnellab-mpi)
  set_tests_properties(e2e.study_mpi e2e.study_kill PROPERTIES LABELS "e2e;mpi" TIMEOUT 300)
else()
  # Without MPI a study runs on one machine; the MPI tests have nothing to launch.
  set_tests_properties(e2e.study_mpi e2e.study_kill PROPERTIES DISABLED TRUE)
endif()
