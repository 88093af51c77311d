# DPD-ROT: rotational DPD for Brownian colloidal suspensions, as a LAMMPS plugin.
#
#   cmake -S . -B build -DLAMMPS_PREFIX=<LAMMPS install prefix> [-DLAMMPS_SOURCE_DIR=<tree>]
#   cmake --build build          -> build/dpdrotplugin.so, build/lmp, unit tests
#
# LAMMPS_PREFIX is the prefix that scripts/setup.sh installs (it holds lib/cmake/LAMMPS,
# bin/lmp and a copy of the source tree in share/lammps-src). A user's own LAMMPS
# works too: its install prefix as LAMMPS_PREFIX (or its lib/cmake/LAMMPS folder as
# LAMMPS_DIR) and its source tree as LAMMPS_SOURCE_DIR.
cmake_minimum_required(VERSION 3.16)
project(dpdrot VERSION 0.1.0 LANGUAGES CXX)

if(CMAKE_SOURCE_DIR STREQUAL CMAKE_BINARY_DIR)
  message(FATAL_ERROR "Build out of source: cmake -S . -B build")
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

set(LAMMPS_PREFIX "" CACHE PATH "Install prefix of the LAMMPS to build against")
set(LAMMPS_SOURCE_DIR "" CACHE PATH "LAMMPS source tree (top or src/); default LAMMPS_PREFIX/share/lammps-src")
option(DPDROT_TESTS "Build the C++ unit tests" ON)

# --- LAMMPS: settings (LAMMPS_SMALLBIG, MPI) from its exported target ------------
# a new LAMMPS_PREFIX (setup's cache key changed) must not keep the LAMMPS found before
if(NOT "${LAMMPS_PREFIX}" STREQUAL "${DPDROT_CONFIGURED_PREFIX}")
  unset(LAMMPS_DIR CACHE)
  unset(LAMMPS_BINARY CACHE)
  unset(LAMMPS_HARNESS_DIR CACHE)
  set(DPDROT_CONFIGURED_PREFIX "${LAMMPS_PREFIX}" CACHE INTERNAL "LAMMPS_PREFIX of the last configure")
endif()
find_package(LAMMPS CONFIG REQUIRED HINTS ${LAMMPS_PREFIX}/lib/cmake/LAMMPS)
get_filename_component(LAMMPS_INSTALL_PREFIX ${LAMMPS_DIR}/../../.. ABSOLUTE)
if(NOT LAMMPS_SOURCE_DIR)
  set(LAMMPS_SOURCE_DIR ${LAMMPS_INSTALL_PREFIX}/share/lammps-src)
endif()
if(EXISTS ${LAMMPS_SOURCE_DIR}/src/lammps.h)
  set(LAMMPS_HEADER_DIR ${LAMMPS_SOURCE_DIR}/src)
elseif(EXISTS ${LAMMPS_SOURCE_DIR}/lammps.h)
  set(LAMMPS_HEADER_DIR ${LAMMPS_SOURCE_DIR})
else()
  message(FATAL_ERROR "No LAMMPS headers in LAMMPS_SOURCE_DIR=${LAMMPS_SOURCE_DIR}")
endif()
get_filename_component(LAMMPS_TOP ${LAMMPS_HEADER_DIR}/.. ABSOLUTE)
get_target_property(LAMMPS_LIBRARY LAMMPS::lammps IMPORTED_LOCATION_RELEASE)
if(NOT LAMMPS_LIBRARY)
  get_target_property(LAMMPS_LIBRARY LAMMPS::lammps IMPORTED_LOCATION)
endif()
get_filename_component(LAMMPS_LIBDIR ${LAMMPS_LIBRARY} DIRECTORY)
find_program(LAMMPS_BINARY NAMES lmp lmp_mpi HINTS ${LAMMPS_LIBDIR}/../bin ${LAMMPS_INSTALL_PREFIX}/bin NO_DEFAULT_PATH)
if(NOT LAMMPS_BINARY)
  message(FATAL_ERROR "No lmp binary beside ${LAMMPS_LIBRARY}")
endif()
# the release (no older than the oldest supported), a shared library, PLUGIN and the
# packages the tests need: cmake/check_lammps.cmake stops with a clear message otherwise
include(${CMAKE_CURRENT_SOURCE_DIR}/cmake/check_lammps.cmake)
dpdrot_check_lammps()

# /omp styles need the OPENMP package's headers in the tree and OpenMP itself
find_package(OpenMP COMPONENTS CXX)
if(OpenMP_CXX_FOUND AND EXISTS ${LAMMPS_HEADER_DIR}/OPENMP/thr_omp.h)
  set(DPDROT_OPENMP ON)
else()
  set(DPDROT_OPENMP OFF)
  message(STATUS "DPD-ROT: building without the /omp styles")
endif()

find_path(RANDOM123_INCLUDE_DIR Random123/philox.h REQUIRED)

# --- the physics, header-only: kernel + noise ---------------------------------------
add_library(dpdrot_kernel INTERFACE)
target_include_directories(dpdrot_kernel INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/src ${RANDOM123_INCLUDE_DIR})
# no errno, no trapping floating point: the sweep's lanes (conditional square roots,
# std::floor) may then run on SIMD lanes; -fopenmp-simd honours "omp simd" without OpenMP;
# no contraction into FMAs, so that the plugin rounds as LAMMPS does (fix mvv/rot at lambda
# 1/2 is fix nve/sphere bit for bit) and a native build's trajectories stay those of a
# portable one but for the lanes' exp (FMA would gain about 8 %, doc/benchmarks.md).
# The plugin and the kernel tests are compiled alike.
target_compile_options(dpdrot_kernel INTERFACE -fno-math-errno -fno-trapping-math -fopenmp-simd
  -ffp-contract=off)
# the host's instruction set (the default; AVX2/AVX-512 lanes: fix shardlow/rot 1.12-1.28 x
# faster, doc/benchmarks.md). OFF builds portable code (SSE2), whose sweep takes the scalar
# passes, for a plugin that must run on other machines than the one that built it. Either
# build gives the same physics; the lanes' exp changes the last bits, and so the
# realization of every run (the tests' margins hold for both, bench/realizations.py).
option(DPDROT_NATIVE "Build the plugin for the host's instruction set (-march=native)" ON)
if(DPDROT_NATIVE)
  include(CheckCXXCompilerFlag)
  check_cxx_compiler_flag(-march=native DPDROT_HAVE_MARCH_NATIVE)
  if(DPDROT_HAVE_MARCH_NATIVE)
    target_compile_options(dpdrot_kernel INTERFACE -march=native)
  else()
    message(STATUS "DPD-ROT: the compiler has no -march=native; building portable code")
  endif()
endif()

# --- the plugin ---------------------------------------------------------------------
set(DPDROT_SOURCES src/dpdrotplugin.cpp src/pair_dpd_rot.cpp src/pair_exp_colloid.cpp
  src/fix_mvv_rot.cpp src/fix_reneighbor_shear.cpp src/fix_shardlow_rot.cpp src/dpdrot_sweep_list.cpp src/compute_pressure_rot.cpp
  src/compute_pressure_rot_types.cpp
  src/compute_stress_rot_atom.cpp src/dpdrot_asym_sources.cpp)
if(DPDROT_OPENMP)
  list(APPEND DPDROT_SOURCES src/pair_dpd_rot_omp.cpp src/pair_exp_colloid_omp.cpp
    src/fix_shardlow_rot_omp.cpp src/fix_mvv_rot_omp.cpp)
endif()
add_library(dpdrotplugin MODULE ${DPDROT_SOURCES})
target_include_directories(dpdrotplugin PRIVATE ${LAMMPS_HEADER_DIR})
target_link_libraries(dpdrotplugin PRIVATE LAMMPS::lammps dpdrot_kernel)
target_compile_options(dpdrotplugin PRIVATE -Wall -Wextra -Wno-unused-parameter)
if(DPDROT_OPENMP)
  target_include_directories(dpdrotplugin PRIVATE ${LAMMPS_HEADER_DIR}/OPENMP)
  target_compile_definitions(dpdrotplugin PRIVATE DPDROT_HAVE_OPENMP)
  target_link_libraries(dpdrotplugin PRIVATE OpenMP::OpenMP_CXX)
endif()
set_target_properties(dpdrotplugin PROPERTIES PREFIX "" SUFFIX ".so"
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

# --- launcher: build/lmp runs the matching LAMMPS from any directory and under mpirun
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/scripts/lmp.in ${CMAKE_BINARY_DIR}/lmp
  FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE
                   WORLD_READ WORLD_EXECUTE @ONLY)
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/scripts/env.sh.in ${CMAKE_BINARY_DIR}/env.sh @ONLY)

# --- tests ----------------------------------------------------------------------------
if(DPDROT_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  find_package(Eigen3 3.3 REQUIRED NO_MODULE)
  add_executable(test_kernel unittest/test_kernel.cpp unittest/test_cells.cpp
    unittest/test_sweep_list.cpp src/dpdrot_sweep_list.cpp)
  target_link_libraries(test_kernel PRIVATE dpdrot_kernel Eigen3::Eigen GTest::gtest_main)
  include(GoogleTest)
  gtest_discover_tests(test_kernel)
  find_program(SYSTEM_PYTHON /usr/bin/python3 NO_DEFAULT_PATH)
  if(NOT SYSTEM_PYTHON)
    set(SYSTEM_PYTHON python3)
  endif()
  add_test(NAME pytest
    COMMAND ${SYSTEM_PYTHON} -m pytest -q -ra --durations=25 -n 2 --dist loadfile ${CMAKE_CURRENT_SOURCE_DIR}/unittest
    WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
  set_tests_properties(pytest PROPERTIES ENVIRONMENT "DPDROT_BUILD=${CMAKE_BINARY_DIR}" TIMEOUT 3000)
endif()

# --- LAMMPS's force-style test harness (test_pair_style, test_fix_timestep) -------------
option(DPDROT_HARNESS "Build and run LAMMPS's force-style harness on the plugin's styles" ON)
if(DPDROT_TESTS AND DPDROT_HARNESS)
  add_subdirectory(unittest/force-styles)
endif()
