# WOODBEAM package, for a LAMMPS source tree: copy this file to cmake/Modules/Packages/
# and src/WOODBEAM to src/, list WOODBEAM in cmake/CMakeLists.txt (cmake/install_in_lammps.sh
# does all three), then configure LAMMPS with -D PKG_WOODBEAM=on. LAMMPS' CMakeLists.txt
# compiles the sources and registers the styles like any package's; this file adds what
# WOODBEAM needs beyond that. The WOODBEAM project's own build includes it too.

# the LAMMPS versions WOODBEAM is built and tested against (the one place of this list)
set(WOODBEAM_LAMMPS_VERSIONS 4Feb2025 4Jul2026)

# VERSION_H: a LAMMPS src/version.h. Sets NAME_VAR to the version as LAMMPS names it
# (4Feb2025) and NUMBER_VAR to yyyymmdd; stops with one message for other versions.
function(woodbeam_lammps_version version_h name_var number_var)
  file(STRINGS "${version_h}" _line REGEX "define LAMMPS_VERSION ")
  if(NOT _line MATCHES "\"([0-9]+) ([A-Z][a-z][a-z]) ([0-9][0-9][0-9][0-9])\"")
    message(FATAL_ERROR "WOODBEAM: no LAMMPS version in ${version_h}")
  endif()
  set(_name "${CMAKE_MATCH_1}${CMAKE_MATCH_2}${CMAKE_MATCH_3}")
  if(NOT _name IN_LIST WOODBEAM_LAMMPS_VERSIONS)
    string(REPLACE ";" " and " _known "${WOODBEAM_LAMMPS_VERSIONS}")
    message(FATAL_ERROR "WOODBEAM: this is LAMMPS ${CMAKE_MATCH_1} ${CMAKE_MATCH_2} ${CMAKE_MATCH_3} "
      "(${version_h}); WOODBEAM supports LAMMPS ${_known}")
  endif()
  set(_months x Jan Feb Mar Apr May Jun Jul Aug Sep Oct Nov Dec)
  list(FIND _months "${CMAKE_MATCH_2}" _m)
  math(EXPR _number "${CMAKE_MATCH_3} * 10000 + ${_m} * 100 + ${CMAKE_MATCH_1}")
  set(${name_var} "${_name}" PARENT_SCOPE)
  set(${number_var} "${_number}" PARENT_SCOPE)
endfunction()

# the compile options of the SIMD loops in DIR (a copy of src/WOODBEAM), from their one
# list DIR/simd_flags.txt (also read by Install.sh), for GCC and Clang
function(woodbeam_simd_options dir)
  file(STRINGS "${dir}/simd_flags.txt" _lines REGEX "^[A-Za-z0-9_]+\\.cpp ")
  foreach(_line IN LISTS _lines)
    separate_arguments(_words UNIX_COMMAND "${_line}")
    list(POP_FRONT _words _file)
    set_property(SOURCE ${dir}/${_file} APPEND PROPERTY COMPILE_OPTIONS
      "$<$<OR:$<CXX_COMPILER_ID:GNU>,$<CXX_COMPILER_ID:Clang>>:${_words}>")
  endforeach()
endfunction()

# PETSc for fix beam/load's static solves (Debian: petsc-dev; pkg-config name PETSc).
# Sets WOODBEAM_PETSC_FOUND and the imported target PkgConfig::WOODBEAM_PETSC; without it
# the package builds, and fix beam/load's preload stops with a WOODBEAM: ERROR naming
# the package to install.
function(woodbeam_find_petsc)
  find_package(PkgConfig QUIET)
  if(PkgConfig_FOUND)
    pkg_check_modules(WOODBEAM_PETSC QUIET IMPORTED_TARGET GLOBAL PETSc)
  endif()
  if(WOODBEAM_PETSC_FOUND)
    message(STATUS "WOODBEAM: PETSc ${WOODBEAM_PETSC_VERSION} (fix beam/load's static solves)")
  else()
    message(WARNING "WOODBEAM: PETSc not found: fix beam/load's static pre-load will stop with an "
      "ERROR. Install Debian's petsc-dev (apt-get install petsc-dev pkg-config) and configure again")
  endif()
  set(WOODBEAM_PETSC_FOUND ${WOODBEAM_PETSC_FOUND} PARENT_SCOPE)
endfunction()

if(WOODBEAM_VERSION_FUNCTION_ONLY)
  return()
endif()

woodbeam_lammps_version(${LAMMPS_SOURCE_DIR}/version.h _wb_name _wb_number)
message(STATUS "WOODBEAM package for LAMMPS ${_wb_name}")
# atom_style bpm/sphere (every WOODBEAM deck) is BPM's
pkg_depends(WOODBEAM BPM)

file(GLOB _wb_sources CONFIGURE_DEPENDS ${LAMMPS_SOURCE_DIR}/WOODBEAM/[^.]*.cpp)
# the compile-time guards of woodbeam_compat.h (WOODBEAM's sources only: the other
# objects stay those of a LAMMPS without WOODBEAM, for ccache)
set_property(SOURCE ${_wb_sources} APPEND PROPERTY COMPILE_DEFINITIONS
  WOODBEAM_LAMMPS_VERSION_NUMBER=${_wb_number})
woodbeam_simd_options(${LAMMPS_SOURCE_DIR}/WOODBEAM)
woodbeam_find_petsc()
if(WOODBEAM_PETSC_FOUND)
  set_property(SOURCE ${LAMMPS_SOURCE_DIR}/WOODBEAM/beam_static_solver.cpp APPEND PROPERTY
    COMPILE_DEFINITIONS WOODBEAM_HAVE_PETSC)
  target_link_libraries(lammps PRIVATE PkgConfig::WOODBEAM_PETSC)
endif()
