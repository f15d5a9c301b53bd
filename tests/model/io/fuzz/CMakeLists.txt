# libFuzzer targets for the two vehicle readers (clang only; ./run fuzz runs every fuzz_*).
# The geometry sources are compiled into each target so that they are instrumented too.
set(TL_FUZZ_GEOMETRY_SOURCES
  io/inp_reader.cpp io/list_directed.cpp io/toml_vehicle.cpp geometry/flat_panel.cpp
  geometry/mesh.cpp geometry/mesh_summary.cpp
  geometry/offsets.cpp geometry/panel_frame.cpp geometry/panelizer.cpp geometry/placement.cpp
  geometry/profile.cpp geometry/vehicle.cpp)
list(TRANSFORM TL_FUZZ_GEOMETRY_SOURCES PREPEND ${PROJECT_SOURCE_DIR}/model/)

foreach(target fuzz_inp_reader fuzz_toml_vehicle)
  add_executable(${target} ${target}.cpp ${TL_FUZZ_GEOMETRY_SOURCES})
  tl_fuzz_target(${target})
  target_link_libraries(${target} PRIVATE tl_common Eigen3::Eigen tl_toml)
endforeach()
