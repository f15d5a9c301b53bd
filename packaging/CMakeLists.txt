# Installing TunnelLab (cmake --install, ./run install) and its Debian package (cpack, ./run
# package): every install rule and the CPack settings live here (docs/installation.md).
include(GNUInstallDirs)

# The data a user needs, where tunnellab-gui looks for it: share/tunnellab/ (a fixed convention).
set(TL_INSTALL_DATADIR ${CMAKE_INSTALL_DATADIR}/tunnellab)
# A library that only this package's programs load goes in lib/<multiarch>/tunnellab (Debian
# policy 10.2; in lib/tunnellab CPack's DEB generator would add needless ldconfig calls).
if(CMAKE_LIBRARY_ARCHITECTURE AND NOT CMAKE_INSTALL_LIBDIR MATCHES "/${CMAKE_LIBRARY_ARCHITECTURE}$")
  set(TL_INSTALL_PRIVATE_LIBDIR ${CMAKE_INSTALL_LIBDIR}/${CMAKE_LIBRARY_ARCHITECTURE}/tunnellab)
else()
  set(TL_INSTALL_PRIVATE_LIBDIR ${CMAKE_INSTALL_LIBDIR}/tunnellab)
endif()

# --- the programs and the one shared library they load --------------------------------------
set(TL_PROGRAMS tunnellab)
if(TL_BUILD_GUI)
  # tunnellab-plot: `tunnellab plot` execs it beside itself (app/plot_exec.cpp).
  list(APPEND TL_PROGRAMS tunnellab-gui tunnellab-plot)
endif()
# `tunnellab study` and `sweep` exec it beside themselves under mpirun or srun (docs/studies.md).
if(TARGET tunnellab-mpi)
  list(APPEND TL_PROGRAMS tunnellab-mpi)
endif()
# Relative, so that the installed tree (or the package unpacked anywhere) finds its own library
# and never the build tree's; the linker writes it as RUNPATH.
set_target_properties(${TL_PROGRAMS} PROPERTIES
  INSTALL_RPATH "$ORIGIN/../${TL_INSTALL_PRIVATE_LIBDIR}")
install(TARGETS ${TL_PROGRAMS} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
if(TARGET tl_passive_openmp_wait)
  install(TARGETS tl_passive_openmp_wait LIBRARY DESTINATION ${TL_INSTALL_PRIVATE_LIBDIR}
    PERMISSIONS OWNER_READ OWNER_WRITE GROUP_READ WORLD_READ)
endif()

# --- the examples: vehicles, the rig, the calibration schedule and cases, the session scripts --
# Laid out as in the repository, so that the scripts' relative paths (rig = "../rig.toml") hold.
# Left out: demo.sh, sweeps/ and make_sample.py, which run from a source tree's build/.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/examples/ DESTINATION ${TL_INSTALL_DATADIR}/examples
  FILES_MATCHING PATTERN "*.toml" PATTERN "*.csv" PATTERN "*.inp"
  PATTERN sweeps EXCLUDE)

# --- documentation, the manual pages, the desktop entry, bash completion ---------------------
# share/doc/tunnellab/, README.md beside docs/ as in the repository so that its links hold.
set(TL_INSTALL_DOCDIR ${CMAKE_INSTALL_DATAROOTDIR}/doc/tunnellab)
install(FILES ${PROJECT_SOURCE_DIR}/README.md copyright DESTINATION ${TL_INSTALL_DOCDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/docs DESTINATION ${TL_INSTALL_DOCDIR})

find_program(TL_HELP2MAN help2man)
if(TL_HELP2MAN AND TL_BUILD_GUI)
  # The pages are the programs' --help, laid out by help2man (man_pages.sh).
  set(man_dir ${CMAKE_CURRENT_BINARY_DIR}/man)
  add_custom_command(OUTPUT ${man_dir}/tunnellab.1.gz
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/man_pages.sh $<TARGET_FILE:tunnellab>
            $<TARGET_FILE:tunnellab-gui> ${man_dir}
    DEPENDS tunnellab tunnellab-gui man_pages.sh tunnellab.bash-completion
    COMMENT "Writing the manual pages from --help (help2man)")
  set(man_outputs ${man_dir}/tunnellab.1.gz)
  if(TARGET tunnellab-mpi)
    # Written by hand: it is not run by hand, and its --help is tunnellab's (the page says so).
    set(mpi_page ${CMAKE_CURRENT_BINARY_DIR}/man-mpi/tunnellab-mpi.1.gz)
    add_custom_command(OUTPUT ${mpi_page}
      COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_CURRENT_BINARY_DIR}/man-mpi
      COMMAND gzip -9nc ${CMAKE_CURRENT_SOURCE_DIR}/tunnellab-mpi.1 > ${mpi_page}
      DEPENDS tunnellab-mpi.1)
    list(APPEND man_outputs ${mpi_page})
    install(FILES ${mpi_page} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
  endif()
  add_custom_target(tl_man_pages ALL DEPENDS ${man_outputs})
  install(DIRECTORY ${man_dir}/ DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
else()
  message(STATUS "No manual pages: they need help2man (./run setup) and the GUI's --help")
endif()

if(TL_BUILD_GUI)
  install(FILES tunnellab.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
  install(FILES tunnellab.svg DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
endif()
install(FILES tunnellab.bash-completion DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions
  RENAME tunnellab)

# What `./run install` and `./run package` build: the installed files and nothing else (the
# tests and benchmarks are not installed, and `install` does not build `all`: see top level).
add_custom_target(tl_installed DEPENDS ${TL_PROGRAMS})
if(TARGET tl_man_pages)
  add_dependencies(tl_installed tl_man_pages)
endif()

# --- the Debian package (CPack's DEB generator) ----------------------------------------------
set(TL_PACKAGE_MAINTAINER "TunnelLab maintainers <maintainers@tunnellab.example.org>"
  CACHE STRING "The Debian package's Maintainer field: the lab that builds and hands it out")
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME tunnellab)
# The version's one owner is project(VERSION) at the top, which also fills common/version.hpp.
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_DEBIAN_PACKAGE_RELEASE 1)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_PACKAGE_CONTACT "${TL_PACKAGE_MAINTAINER}")
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "${TL_PACKAGE_MAINTAINER}")
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
  "forces on an underwater vehicle near a wall: water tunnel and panel code")
set(CPACK_PACKAGE_DESCRIPTION [=[
TunnelLab is the lab application for measuring the hydrodynamic forces and
moments on an underwater-vehicle model near a wall in a water tunnel, and for
predicting them with its own boundary-element (BIEM) panel code.
.
It reads the six load cells of the dynamometer through a Comedi board (or a
simulated tunnel), calibrates the balance by least squares, applies the zero,
shaft-pressure and window-deflection corrections, reduces the loads to
suction-force and pitch-moment coefficients with their uncertainties, stores
everything in an SQLite notebook, and plots the measured coefficients beside
the predicted ones.
.
The package holds the command-line program tunnellab, the window
tunnellab-gui, the example vehicles, rig, calibration schedule and session
scripts in /usr/share/tunnellab/examples, and the documentation.]=])
# Depends from the shared libraries the programs load (Qt, Qwt, libgomp...). SQLite, Nettle,
# comedilib, toml++ and SQLiteCpp are linked in (the top CMakeLists.txt says why; copyright
# names them), so they need no package at run time, except libcomedi0 for what it installs
# beside its library: the iocard group and the udev rule that give it /dev/comedi*. OpenBLAS is
# not among them: the programs solve by GMRES, and only the dense LU, which none of them asks
# for (the tests and bench_biem do), opens it (model/biem/lapack.hpp).
set(CPACK_DEBIAN_PACKAGE_DEPENDS "libcomedi0")
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_STRIP_FILES ON)
# The Debian changelog belongs in the package only: it is a component that `cmake --install`
# leaves out (EXCLUDE_FROM_ALL) and the one package gathers with the rest.
string(TIMESTAMP TL_PACKAGE_DATE "%a, %d %b %Y %H:%M:%S +0000" UTC)
configure_file(changelog.Debian.in ${CMAKE_CURRENT_BINARY_DIR}/changelog.Debian @ONLY)
add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/changelog.Debian.gz
  COMMAND gzip -9nc ${CMAKE_CURRENT_BINARY_DIR}/changelog.Debian > changelog.Debian.gz
  DEPENDS ${CMAKE_CURRENT_BINARY_DIR}/changelog.Debian)
add_custom_target(tl_debian_changelog ALL DEPENDS ${CMAKE_CURRENT_BINARY_DIR}/changelog.Debian.gz)
add_dependencies(tl_installed tl_debian_changelog)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/changelog.Debian.gz DESTINATION ${TL_INSTALL_DOCDIR}
  COMPONENT debian EXCLUDE_FROM_ALL)
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_COMPONENTS_GROUPING ALL_COMPONENTS_IN_ONE)
set(CPACK_COMPONENTS_ALL Unspecified debian)
# Relative: under the build tree, or under `cpack -B DIR`.
set(CPACK_OUTPUT_FILE_PREFIX packages)
include(CPack)
