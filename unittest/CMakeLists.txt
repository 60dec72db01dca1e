# C++ unit tests of the pure mechanics (no LAMMPS) and the pytest suite that
# drives the WOODBEAM-enabled LAMMPS, one CTest test per pytest file.
find_package(GTest)
file(GLOB _cpp_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cpp/test_*.cpp)
if(_cpp_tests AND NOT GTest_FOUND)
  message(FATAL_ERROR "WOODBEAM: GoogleTest not found: apt-get install libgtest-dev")
endif()
# the LAMMPS-free mechanics sources (the SIMD beam loop and Gear passes), with the flags
# the package uses
add_library(woodbeam_mech STATIC ${CMAKE_SOURCE_DIR}/src/WOODBEAM/beam_batch.cpp
  ${CMAKE_SOURCE_DIR}/src/WOODBEAM/gear_batch.cpp ${CMAKE_SOURCE_DIR}/src/WOODBEAM/isa_level.cpp)
target_include_directories(woodbeam_mech PUBLIC ${CMAKE_SOURCE_DIR}/src/WOODBEAM)
target_compile_options(woodbeam_mech PRIVATE
  $<$<OR:$<CXX_COMPILER_ID:GNU>,$<CXX_COMPILER_ID:Clang>>:-fno-math-errno -fno-trapping-math -fopenmp-simd>)
set_source_files_properties(${CMAKE_SOURCE_DIR}/src/WOODBEAM/gear_batch.cpp PROPERTIES COMPILE_OPTIONS "$<$<OR:$<CXX_COMPILER_ID:GNU>,$<CXX_COMPILER_ID:Clang>>:-ffp-contract=off>")
# the static solver without PETSc (the build of a machine without petsc-dev): its own test
list(FILTER _cpp_tests EXCLUDE REGEX "test_static_solver_nopetsc")
add_executable(test_static_solver_nopetsc ${CMAKE_CURRENT_SOURCE_DIR}/cpp/test_static_solver_nopetsc.cpp
  ${CMAKE_SOURCE_DIR}/src/WOODBEAM/beam_static_solver.cpp)
target_include_directories(test_static_solver_nopetsc PRIVATE ${CMAKE_SOURCE_DIR}/src/WOODBEAM)
target_link_libraries(test_static_solver_nopetsc PRIVATE MPI::MPI_CXX GTest::gtest GTest::gtest_main)
add_test(NAME cpp.test_static_solver_nopetsc COMMAND test_static_solver_nopetsc)
foreach(_src ${_cpp_tests})
  get_filename_component(_name ${_src} NAME_WE)
  add_executable(${_name} ${_src})
  target_include_directories(${_name} PRIVATE ${CMAKE_SOURCE_DIR}/src/WOODBEAM)
  target_link_libraries(${_name} PRIVATE woodbeam_mech GTest::gtest GTest::gtest_main)
  add_test(NAME cpp.${_name} COMMAND ${_name})
endforeach()

set(WOODBEAM_PYTHON /usr/bin/python3 CACHE FILEPATH "Python with Debian's numpy/pytest")
file(GLOB _py_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/python/test_*.py)
foreach(_src ${_py_tests})
  get_filename_component(_name ${_src} NAME_WE)
  add_test(NAME py.${_name}
    COMMAND ${WOODBEAM_PYTHON} -m pytest -q -p no:cacheprovider ${_src}
    WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  set_tests_properties(py.${_name} PROPERTIES
    ENVIRONMENT "WOODBEAM_BUILD=${CMAKE_BINARY_DIR};${WOODBEAM_TEST_ENV};OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
endforeach()
# the in-tree test may build LAMMPS twice (cmake/build_in_tree.sh; cached afterwards)
if(TEST py.test_in_tree)
  set_tests_properties(py.test_in_tree PROPERTIES TIMEOUT 5400)
endif()
