# WOODBEAM: a LAMMPS package for 2D Timoshenko beam lattices of wood.
#
# This top-level project
#  1. finds a LAMMPS source tree (LAMMPS_SOURCE_DIR) or fetches Debian's source package
#     of the version WOODBEAM_LAMMPS_VERSION selects into a cache outside the checkout
#     (cmake/fetch_lammps.sh); the supported versions are listed in
#     cmake/Modules/Packages/WOODBEAM.cmake,
#  2. builds LAMMPS with src/WOODBEAM as a regular package (through a symlink
#     overlay, cmake/make_overlay.sh) in a cache dir keyed by version and options,
#     so clean clones reuse it and an edit of one WOODBEAM file rebuilds that file,
#  3. builds the same sources as a plugin (woodbeamplugin.so),
#  4. builds the C++ unit tests and registers all tests with CTest.
cmake_minimum_required(VERSION 3.20)
project(woodbeam VERSION 0.1 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

set(LAMMPS_SOURCE_DIR "" CACHE PATH "Existing LAMMPS source tree, 4Feb2025 or 4Jul2026 (nothing is downloaded)")
set(WOODBEAM_LAMMPS_VERSION "" CACHE STRING
    "LAMMPS version to download and build: 4Feb2025 (the default, Debian stable's) or 4Jul2026 (Debian sid's); with LAMMPS_SOURCE_DIR: that tree's")
set(WOODBEAM_VERSION_FUNCTION_ONLY ON)
include(${CMAKE_SOURCE_DIR}/cmake/Modules/Packages/WOODBEAM.cmake)
unset(WOODBEAM_VERSION_FUNCTION_ONLY)
string(REPLACE ";" " or " _known "${WOODBEAM_LAMMPS_VERSIONS}")
if(DEFINED ENV{WOODBEAM_CACHE})
  set(_cache_default "$ENV{WOODBEAM_CACHE}")
else()
  set(_cache_default "$ENV{HOME}/.cache/woodbeam")
endif()
set(WOODBEAM_CACHE_DIR "${_cache_default}" CACHE PATH "Cache for the LAMMPS source and build")
set(WOODBEAM_LAMMPS_PACKAGES "MOLECULE;BPM;PLUGIN;EXTRA-FIX;GRANULAR" CACHE STRING
    "LAMMPS packages built besides WOODBEAM")
option(WOODBEAM_BUILD_TESTS "Build the C++ unit tests" ON)
set(WOODBEAM_REFERENCE_BUILD "" CACHE PATH
    "Build dir of WOODBEAM on the other LAMMPS version, for the test that compares their results")
option(WOODBEAM_PLUGIN_ONLY "Only build woodbeamplugin.so against LAMMPS_SOURCE_DIR's headers (no LAMMPS build, no tests)" OFF)

find_package(MPI COMPONENTS CXX)
if(NOT MPI_CXX_FOUND)
  message(FATAL_ERROR "WOODBEAM: MPI not found: install Debian's Open MPI (apt-get install libopenmpi-dev openmpi-bin)")
endif()
find_package(Python3 COMPONENTS Interpreter)

# ---- 1. LAMMPS source -------------------------------------------------------
if(WOODBEAM_LAMMPS_VERSION AND NOT WOODBEAM_LAMMPS_VERSION IN_LIST WOODBEAM_LAMMPS_VERSIONS)
  message(FATAL_ERROR "WOODBEAM: WOODBEAM_LAMMPS_VERSION=${WOODBEAM_LAMMPS_VERSION} is not supported: choose ${_known}")
endif()
if(LAMMPS_SOURCE_DIR)
  get_filename_component(LMP_ROOT "${LAMMPS_SOURCE_DIR}" ABSOLUTE)
else()
  if(NOT WOODBEAM_LAMMPS_VERSION)
    list(GET WOODBEAM_LAMMPS_VERSIONS 0 _fetch)
  else()
    set(_fetch ${WOODBEAM_LAMMPS_VERSION})
  endif()
  execute_process(COMMAND bash ${CMAKE_SOURCE_DIR}/cmake/fetch_lammps.sh ${WOODBEAM_CACHE_DIR} ${_fetch}
    OUTPUT_VARIABLE LMP_ROOT ERROR_VARIABLE _err RESULT_VARIABLE _rc OUTPUT_STRIP_TRAILING_WHITESPACE)
  if(_rc)
    message(FATAL_ERROR "${_err}")
  endif()
endif()
if(NOT EXISTS "${LMP_ROOT}/src/version.h" OR NOT EXISTS "${LMP_ROOT}/cmake/CMakeLists.txt")
  message(FATAL_ERROR "WOODBEAM: LAMMPS_SOURCE_DIR=${LMP_ROOT} is not a LAMMPS source tree "
    "(no src/version.h or cmake/CMakeLists.txt): point it at the top of a LAMMPS ${_known} tree, or unset it to download one")
endif()
woodbeam_lammps_version(${LMP_ROOT}/src/version.h LMP_VERSION LMP_VERSION_NUMBER)
if(WOODBEAM_LAMMPS_VERSION AND NOT WOODBEAM_LAMMPS_VERSION STREQUAL LMP_VERSION)
  message(FATAL_ERROR "WOODBEAM: WOODBEAM_LAMMPS_VERSION=${WOODBEAM_LAMMPS_VERSION}, but LAMMPS_SOURCE_DIR=${LMP_ROOT} is LAMMPS ${LMP_VERSION}: "
    "unset one of them")
endif()
message(STATUS "WOODBEAM: LAMMPS ${LMP_VERSION}")

if(NOT WOODBEAM_PLUGIN_ONLY)
# ---- 2. LAMMPS build, cached outside the checkout ---------------------------
set(_opts "${LMP_VERSION_NUMBER};${LMP_ROOT};${WOODBEAM_LAMMPS_PACKAGES};${CMAKE_BUILD_TYPE};${CMAKE_CXX_COMPILER_ID};${CMAKE_CXX_COMPILER_VERSION}")
string(SHA1 _key "${_opts}")
string(SUBSTRING "${_key}" 0 12 _key)
set(LMP_OVERLAY "${WOODBEAM_CACHE_DIR}/lammps-${LMP_VERSION_NUMBER}-${_key}/tree")
set(LMP_BUILD "${WOODBEAM_CACHE_DIR}/lammps-${LMP_VERSION_NUMBER}-${_key}/build")
execute_process(COMMAND bash ${CMAKE_SOURCE_DIR}/cmake/make_overlay.sh ${LMP_ROOT} ${LMP_OVERLAY}
  ${CMAKE_SOURCE_DIR}/src/WOODBEAM RESULT_VARIABLE _rc ERROR_VARIABLE _err)
if(_rc)
  message(FATAL_ERROR "${_err}")
endif()

# The cached build is shared by every checkout on the machine: claim it for this one
# (again before every build, in the lammps target below).
execute_process(COMMAND bash ${CMAKE_SOURCE_DIR}/cmake/claim_cache.sh ${LMP_OVERLAY} ${LMP_BUILD} ${CMAKE_SOURCE_DIR}
  RESULT_VARIABLE _rc OUTPUT_VARIABLE _out ERROR_VARIABLE _err)
if(_rc)
  message(FATAL_ERROR "${_err}")
endif()
if(_out)
  message(STATUS "${_out}")
endif()

set(_lmp_args -DBUILD_MPI=on -DBUILD_SHARED_LIBS=on -DLAMMPS_EXCEPTIONS=on -DPKG_WOODBEAM=on
  -DCMAKE_BUILD_TYPE=${CMAKE_BUILD_TYPE} -DWITH_JPEG=off -DWITH_PNG=off -DWITH_FFMPEG=off
  -DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER})
foreach(_p ${WOODBEAM_LAMMPS_PACKAGES})
  list(APPEND _lmp_args -DPKG_${_p}=on)
endforeach()
find_program(CCACHE ccache)
if(CCACHE)
  list(APPEND _lmp_args -DCMAKE_CXX_COMPILER_LAUNCHER=${CCACHE})
endif()
message(STATUS "WOODBEAM: LAMMPS source ${LMP_ROOT}")
message(STATUS "WOODBEAM: LAMMPS build  ${LMP_BUILD}")
execute_process(COMMAND ${CMAKE_COMMAND} -S ${LMP_OVERLAY}/cmake -B ${LMP_BUILD} ${_lmp_args}
  RESULT_VARIABLE _rc OUTPUT_FILE ${CMAKE_BINARY_DIR}/lammps-configure.log ERROR_FILE ${CMAKE_BINARY_DIR}/lammps-configure.err)
if(_rc)
  file(READ ${CMAKE_BINARY_DIR}/lammps-configure.err _err)
  message(FATAL_ERROR "WOODBEAM: configuring LAMMPS failed (log: ${CMAKE_BINARY_DIR}/lammps-configure.log):\n${_err}")
endif()

include(ProcessorCount)
ProcessorCount(NPROC)
find_program(FLOCK flock)
if(FLOCK)
  # one build at a time in the shared cache (several checkouts may use it)
  set(_lock ${FLOCK} ${WOODBEAM_CACHE_DIR}/lammps-${LMP_VERSION_NUMBER}-${_key}/build.lock)
endif()
add_custom_target(lammps ALL
  COMMAND ${_lock} bash ${CMAKE_SOURCE_DIR}/cmake/build_cached_lammps.sh ${LMP_OVERLAY} ${LMP_BUILD}
          ${CMAKE_SOURCE_DIR} ${NPROC} ${CMAKE_COMMAND}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${LMP_BUILD}/python
  COMMAND ${CMAKE_COMMAND} -E copy_directory ${LMP_ROOT}/python/lammps ${LMP_BUILD}/python/lammps
  COMMAND ${CMAKE_COMMAND} -E create_symlink ${LMP_BUILD}/liblammps.so ${LMP_BUILD}/python/lammps/liblammps.so
  COMMAND ${CMAKE_COMMAND} -E create_symlink ${LMP_BUILD}/lmp ${CMAKE_BINARY_DIR}/lmp
  COMMENT "Building LAMMPS with WOODBEAM in ${LMP_BUILD}"
  USES_TERMINAL)
# this build's paths: for the user's shell (woodbeam-env.sh) and for every ctest test
# (whatever another build's woodbeam-env.sh set in the shell that runs ctest)
set(WOODBEAM_TEST_ENV WOODBEAM_LMP=${LMP_BUILD}/lmp WOODBEAM_PLUGIN=${CMAKE_BINARY_DIR}/woodbeamplugin.so
  WOODBEAM_LAMMPS_VERSION=${LMP_VERSION} WOODBEAM_LAMMPS_SOURCE=${LMP_ROOT}
  WOODBEAM_CACHE_DIR=${WOODBEAM_CACHE_DIR})
# (not for the shell: the reference build is the test suite's)
set(_test_only WOODBEAM_REFERENCE_BUILD=${WOODBEAM_REFERENCE_BUILD} PYTHONPATH=${LMP_BUILD}/python)
set(_env "# source this file: puts WOODBEAM's lmp and LAMMPS python module on the paths\n"
  "export PATH=${LMP_BUILD}:$PATH\n"
  "export PYTHONPATH=${LMP_BUILD}/python\${PYTHONPATH:+:\$PYTHONPATH}\n")
foreach(_v ${WOODBEAM_TEST_ENV})
  string(APPEND _env "export ${_v}\n")
endforeach()
list(APPEND WOODBEAM_TEST_ENV ${_test_only})
file(WRITE ${CMAKE_BINARY_DIR}/woodbeam-env.sh ${_env})

endif()

# ---- 3. the same sources as a LAMMPS plugin ----------------------------------
file(GLOB WOODBEAM_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/WOODBEAM/*.cpp)
add_library(woodbeamplugin MODULE plugin/woodbeamplugin.cpp ${WOODBEAM_SOURCES})
woodbeam_simd_options(${CMAKE_SOURCE_DIR}/src/WOODBEAM)
target_include_directories(woodbeamplugin PRIVATE ${LMP_ROOT}/src ${CMAKE_SOURCE_DIR}/src/WOODBEAM)
target_compile_definitions(woodbeamplugin PRIVATE WOODBEAM_LAMMPS_VERSION_NUMBER=${LMP_VERSION_NUMBER})
target_link_libraries(woodbeamplugin PRIVATE MPI::MPI_CXX)
woodbeam_find_petsc()
if(WOODBEAM_PETSC_FOUND)
  set_property(SOURCE ${CMAKE_SOURCE_DIR}/src/WOODBEAM/beam_static_solver.cpp APPEND PROPERTY
    COMPILE_DEFINITIONS WOODBEAM_HAVE_PETSC)
  target_link_libraries(woodbeamplugin PRIVATE PkgConfig::WOODBEAM_PETSC)
endif()
set_target_properties(woodbeamplugin PROPERTIES PREFIX "" SUFFIX ".so")
if(WOODBEAM_PLUGIN_ONLY)
  message(STATUS "WOODBEAM: plugin only, against the headers of ${LMP_ROOT}/src")
  return()
endif()
add_dependencies(woodbeamplugin lammps)

# ---- 4. tests -----------------------------------------------------------------
enable_testing()
if(WOODBEAM_BUILD_TESTS)
  add_subdirectory(unittest)
endif()
