# daq tests: points, errors, the mock tunnel, the factory, and the Comedi device against a fake
# comedilib (and against /dev/comedi0 when there is one).
tl_add_test(test_daq
            SOURCES test_point.cpp test_errors.cpp test_mock_tunnel.cpp test_mock_signal.cpp
                    test_mock_faults.cpp test_mock_device.cpp test_device_factory.cpp
            LIBS tl_daq)

if(COMEDI_FOUND)
  # The Comedi device code linked against the scripted fake instead of comedilib.
  tl_add_test(test_daq_comedi_fake
              SOURCES test_comedi_open.cpp test_comedi_acquire.cpp test_comedi_faults.cpp
                      test_comedi_volts.cpp test_comedi_boards.cpp fake_comedi.cpp
                      fake_comedi_command.cpp fake_boards.cpp
              LIBS tl_daq_comedi_core)
  target_include_directories(test_daq_comedi_fake PRIVATE ${COMEDI_INCLUDE_DIRS})
  # The real board, skipped when the machine has none.
  tl_add_test(test_daq_comedi_hardware SOURCES test_comedi_hardware.cpp LIBS tl_daq
              LABELS hardware)
endif()
