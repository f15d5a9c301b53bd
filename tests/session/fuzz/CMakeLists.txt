# libFuzzer targets for session scripts and rig files (clang only; ./run fuzz runs every fuzz_*).
# The script and rig sources are compiled in so that they are instrumented too.
foreach(target fuzz_script fuzz_rig)
  add_executable(${target} ${target}.cpp ${PROJECT_SOURCE_DIR}/session/script.cpp
    ${PROJECT_SOURCE_DIR}/session/rig.cpp)
  tl_fuzz_target(${target})
  target_link_libraries(${target} PRIVATE tl_session)
endforeach()
