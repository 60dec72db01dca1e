# WOODBEAM: a LAMMPS package for 2D Timoshenko beam lattices of wood.
#
# This top-level project
#  1. finds a LAMMPS 4Feb2025 source tree (LAMMPS_SOURCE_DIR) or fetches Debian's
#     source package into a cache outside the checkout (cmake/fetch_lammps.sh),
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

set(LAMMPS_SOURCE_DIR "" CACHE PATH "Existing LAMMPS 4Feb2025 source tree (nothing is downloaded)")
if(DEFINED ENV{WOODBEAM_CACHE})
  set(_cache_default "$ENV{WOODBEAM_CACHE}")
else()
  set(_cache_default "$ENV{HOME}/.cache/woodbeam")
endif()
set(WOODBEAM_CACHE_DIR "${_cache_default}" CACHE PATH "Cache for the LAMMPS source and build")
set(WOODBEAM_LAMMPS_PACKAGES "MOLECULE;BPM;PLUGIN;EXTRA-FIX;GRANULAR" CACHE STRING
    "LAMMPS packages built besides WOODBEAM")
option(WOODBEAM_BUILD_TESTS "Build the C++ unit tests" ON)
option(WOODBEAM_PLUGIN_ONLY "Only build woodbeamplugin.so against LAMMPS_SOURCE_DIR's headers (no LAMMPS build, no tests)" OFF)

find_package(MPI COMPONENTS CXX)
if(NOT MPI_CXX_FOUND)
  message(FATAL_ERROR "WOODBEAM: MPI not found: install Debian's Open MPI (apt-get install libopenmpi-dev openmpi-bin)")
endif()
find_package(Python3 COMPONENTS Interpreter)

# ---- 1. LAMMPS source -------------------------------------------------------
if(LAMMPS_SOURCE_DIR)
  get_filename_component(LMP_ROOT "${LAMMPS_SOURCE_DIR}" ABSOLUTE)
else()
  execute_process(COMMAND bash ${CMAKE_SOURCE_DIR}/cmake/fetch_lammps.sh ${WOODBEAM_CACHE_DIR}
    OUTPUT_VARIABLE LMP_ROOT ERROR_VARIABLE _err RESULT_VARIABLE _rc OUTPUT_STRIP_TRAILING_WHITESPACE)
  if(_rc)
    message(FATAL_ERROR "${_err}")
  endif()
endif()
if(NOT EXISTS "${LMP_ROOT}/src/version.h" OR NOT EXISTS "${LMP_ROOT}/cmake/CMakeLists.txt")
  message(FATAL_ERROR "WOODBEAM: LAMMPS_SOURCE_DIR=${LMP_ROOT} is not a LAMMPS source tree "
    "(no src/version.h or cmake/CMakeLists.txt): point it at the top of a LAMMPS 4Feb2025 tree, or unset it to download one")
endif()
file(STRINGS "${LMP_ROOT}/src/version.h" _ver REGEX "LAMMPS_VERSION")
if(NOT _ver MATCHES "4 Feb 2025")
  message(FATAL_ERROR "WOODBEAM: ${LMP_ROOT} is LAMMPS '${_ver}', but WOODBEAM needs LAMMPS 4 Feb 2025")
endif()

if(NOT WOODBEAM_PLUGIN_ONLY)
# ---- 2. LAMMPS build, cached outside the checkout ---------------------------
set(_opts "20250204;${LMP_ROOT};${WOODBEAM_LAMMPS_PACKAGES};${CMAKE_BUILD_TYPE};${CMAKE_CXX_COMPILER_ID};${CMAKE_CXX_COMPILER_VERSION}")
string(SHA1 _key "${_opts}")
string(SUBSTRING "${_key}" 0 12 _key)
set(LMP_OVERLAY "${WOODBEAM_CACHE_DIR}/lammps-20250204-${_key}/tree")
set(LMP_BUILD "${WOODBEAM_CACHE_DIR}/lammps-20250204-${_key}/build")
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
  set(_lock ${FLOCK} ${WOODBEAM_CACHE_DIR}/lammps-20250204-${_key}/build.lock)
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
file(WRITE ${CMAKE_BINARY_DIR}/woodbeam-env.sh
  "# source this file: puts WOODBEAM's lmp and LAMMPS python module on the paths\n"
  "export PATH=${LMP_BUILD}:$PATH\n"
  "export PYTHONPATH=${LMP_BUILD}/python\${PYTHONPATH:+:\$PYTHONPATH}\n"
  "export WOODBEAM_LMP=${LMP_BUILD}/lmp\n"
  "export WOODBEAM_PLUGIN=${CMAKE_BINARY_DIR}/woodbeamplugin.so\n")

endif()

# ---- 3. the same sources as a LAMMPS plugin ----------------------------------
file(GLOB WOODBEAM_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/WOODBEAM/*.cpp)
add_library(woodbeamplugin MODULE plugin/woodbeamplugin.cpp ${WOODBEAM_SOURCES})
# the SIMD beam loop vectorises only without errno semantics (see beam_batch.cpp)
set_source_files_properties(${CMAKE_SOURCE_DIR}/src/WOODBEAM/beam_batch.cpp PROPERTIES
  COMPILE_OPTIONS "$<$<OR:$<CXX_COMPILER_ID:GNU>,$<CXX_COMPILER_ID:Clang>>:-fno-math-errno;-fopenmp-simd>")
target_include_directories(woodbeamplugin PRIVATE ${LMP_ROOT}/src ${CMAKE_SOURCE_DIR}/src/WOODBEAM)
target_link_libraries(woodbeamplugin PRIVATE MPI::MPI_CXX)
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
