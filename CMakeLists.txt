# TunnelLab: measure and predict the forces on an underwater vehicle near a wall.
cmake_minimum_required(VERSION 3.25)
project(TunnelLab VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(TL_WERROR   "Treat compiler warnings as errors (CI turns this on)" OFF)
option(TL_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(TL_BUILD_GUI "Build the Qt/Qwt user interface" ON)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
  set(CMAKE_C_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

add_compile_options(-Wall -Wextra -Wpedantic)
if(TL_WERROR)
  add_compile_options(-Werror)
endif()
if(TL_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenMP)
find_package(CLI11 REQUIRED)
# The C libraries every program needs (SQLite, Nettle, comedilib) are linked in from Debian's
# archives, and toml++'s implementation is compiled here (common/toml_implementation.cpp):
# each shared library a program loads costs its start-up 0.5-1.5 ms on the 2-core VM (mapping,
# relocations, page faults), and `tunnellab` reached main() 7 ms after exec, a third of a
# 900-panel prediction (docs/benchmarks.md). `tunnellab` also links libstdc++ statically
# (app/CMakeLists.txt); its .deb then depends on glibc and libgomp alone (packaging/copyright
# names what it contains).
find_package(tomlplusplus REQUIRED)  # its headers; libtomlplusplus.so is not linked
find_package(nlohmann_json 3 REQUIRED)
find_library(TL_SQLITE3_ARCHIVE NAMES libsqlite3.a REQUIRED)
set(SQLite3_LIBRARY "${TL_SQLITE3_ARCHIVE}" CACHE FILEPATH "SQLite, linked in" FORCE)
find_package(SQLiteCpp REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(NETTLE REQUIRED nettle)
find_library(TL_NETTLE_ARCHIVE NAMES libnettle.a HINTS ${NETTLE_LIBRARY_DIRS} REQUIRED)
pkg_check_modules(COMEDI comedilib)
if(COMEDI_FOUND)
  find_library(TL_COMEDI_ARCHIVE NAMES libcomedi.a HINTS ${COMEDI_LIBRARY_DIRS} REQUIRED)
endif()
# The BIEM's dense LU: LAPACK on OpenBLAS, its OpenMP build (libopenblas-openmp-dev), so that its
# threads are the same libgomp pool as the assembly's, never two pools competing for the cores.
pkg_check_modules(OPENBLAS REQUIRED IMPORTED_TARGET openblas)
# Design studies on several machines (docs/studies.md): OpenMPI when it is installed. Without it
# a study runs on one machine; only tunnellab-mpi, which `tunnellab study` execs under an MPI
# launcher, links libmpi, so that tunnellab's own start-up does not pay for it.
option(TL_WITH_MPI "Build tunnellab-mpi, the MPI runner of studies, when MPI is found" ON)
if(TL_WITH_MPI)
  find_package(MPI COMPONENTS CXX)
endif()
if(TL_BUILD_GUI)
  find_package(Qt5 REQUIRED COMPONENTS Widgets Svg)
  # Debian's Qt5Qwt6.pc asks for Qt5OpenGL, which Qwt's plots do not need: find Qwt directly.
  find_library(QWT_LIBRARY NAMES qwt-qt5 PATHS /usr/lib REQUIRED)
  find_path(QWT_INCLUDE_DIR qwt_plot.h PATH_SUFFIXES qwt REQUIRED)
  add_library(Qwt::Qwt UNKNOWN IMPORTED)
  set_target_properties(Qwt::Qwt PROPERTIES IMPORTED_LOCATION ${QWT_LIBRARY}
    INTERFACE_INCLUDE_DIRECTORIES ${QWT_INCLUDE_DIR}
    INTERFACE_LINK_LIBRARIES "Qt5::Widgets;Qt5::Svg")
endif()

configure_file(common/version.hpp.in ${PROJECT_BINARY_DIR}/generated/common/version.hpp @ONLY)

enable_testing()

# The folders in the order of their dependencies: each may use only those above it
# (docs/architecture.md). common carries the include root, so every header is included by its
# path from the top ("model/geometry/mesh.hpp").
add_subdirectory(common)
add_subdirectory(model)
add_subdirectory(calibration)
add_subdirectory(daq)
add_subdirectory(db)
add_subdirectory(session)
add_subdirectory(study)
add_subdirectory(ui)
add_subdirectory(app)
add_subdirectory(tests)
add_subdirectory(bench)
add_subdirectory(packaging)
# `install` (and so cpack) installs what is built without building `all` first, the tests and
# benchmarks included: ./run install and ./run package build the target tl_installed instead.
set(CMAKE_SKIP_INSTALL_ALL_DEPENDENCY ON)
