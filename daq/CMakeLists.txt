# tl_daq: the Device interface, the mock tunnel, point averaging, and the Comedi board.
#
# The Comedi device code lives in tl_daq_comedi_core, compiled against comedilib's headers but
# not linked to it: tl_daq links it to the real comedilib, and the tests link it to a scripted
# fake (tests/daq/fake_comedi.cpp) that defines the same comedi_* functions.
add_library(tl_daq_base STATIC device.cpp errors.cpp point.cpp mock_tunnel.cpp)
target_link_libraries(tl_daq_base PUBLIC tl_common)

add_library(tl_daq STATIC device_factory.cpp)
target_link_libraries(tl_daq PUBLIC tl_daq_base)

if(COMEDI_FOUND)
  add_library(tl_daq_comedi_core STATIC
    comedi_device.cpp        # open, describe the analog input, choose how to acquire
    comedi_command.cpp       # board-timed: set up, start, stream and stop a command
    comedi_command_test.cpp  # comedi_command_test's passes, and what the board refused
    comedi_stream.cpp        # wait for a command's data, read it, notice a detached board
    comedi_reads.cpp         # software-timed: paced, settled comedi_data_read_delayed
    comedi_calibration.cpp   # counts to volts: softcal file, calibration DACs, linear
    comedi_terms.cpp         # comedilib's constants and errors in the program's terms
    comedi_describe.cpp)     # `tunnellab devices`: a board and its subdevices
  target_include_directories(tl_daq_comedi_core PUBLIC ${COMEDI_INCLUDE_DIRS})
  target_link_libraries(tl_daq_comedi_core PUBLIC tl_daq_base)

  # poll + read on the device file: the other half of what the fake replaces (with the kernel's
  # behaviour of a scripted board).
  add_library(tl_daq_comedi_stream STATIC comedi_fd.cpp)
  target_link_libraries(tl_daq_comedi_stream PUBLIC tl_common)

  target_compile_definitions(tl_daq PUBLIC TL_HAVE_COMEDI=1)
  target_link_libraries(tl_daq PUBLIC tl_daq_comedi_core tl_daq_comedi_stream ${TL_COMEDI_ARCHIVE} m)
else()
  message(STATUS "comedilib not found: tl_daq is built with the mock tunnel only")
endif()
