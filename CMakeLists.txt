# POLYHEDRON: soft frictionless rigid convex polyhedra for LAMMPS.
# Builds LAMMPS from an unmodified source tree (-DLAMMPS_SOURCE_DIR=<tree>) with every POLYHEDRON
# style compiled in, puts the executable at <build>/lmp, and builds the LAMMPS-free geometry kernel,
# its tests and benchmarks. The other route, POLYHEDRON as a package inside a LAMMPS tree
# (-D PKG_POLYHEDRON=on), is tools/install_package.sh with cmake/POLYHEDRON.cmake.
cmake_minimum_required(VERSION 3.19)
project(polyhedron CXX)

set(LAMMPS_SOURCE_DIR "" CACHE PATH "LAMMPS source tree (the folder holding src/ and cmake/)")
if(NOT EXISTS "${LAMMPS_SOURCE_DIR}/src/version.h" OR NOT EXISTS "${LAMMPS_SOURCE_DIR}/cmake/CMakeLists.txt")
  message(FATAL_ERROR "LAMMPS_SOURCE_DIR='${LAMMPS_SOURCE_DIR}' is not a LAMMPS source tree; "
                      "run tools/setup.sh or pass -DLAMMPS_SOURCE_DIR=/path/to/lammps")
endif()
if(EXISTS "${LAMMPS_SOURCE_DIR}/src/POLYHEDRON")
  message(FATAL_ERROR "${LAMMPS_SOURCE_DIR} already holds src/POLYHEDRON: build that tree with "
                      "-D PKG_POLYHEDRON=on instead, or use a tree without it")
endif()
option(POLYHEDRON_TESTS "Build the POLYHEDRON tests" ON)
option(POLYHEDRON_BENCH "Build the POLYHEDRON benchmarks (needs Google Benchmark)" ON)
option(BUILD_MPI "Build LAMMPS with MPI" ON)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
# CHOLMOD (SuiteSparse) factors the Newton minimizer's sparse Hessians (Debian: libsuitesparse-dev)
find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(CHOLMOD_LIBRARY cholmod REQUIRED)
# SuiteSparse_config: where the kernel routes CHOLMOD's allocations (polyhedron_block_cache.cpp)
find_library(SUITESPARSECONFIG_LIBRARY suitesparseconfig REQUIRED)
# the kernel keeps CHOLMOD's OpenMP loops serial (polyhedron_trust_region.cpp); LAMMPS's own
# BUILD_OMP gives the same flags to the copy of the kernel compiled into LAMMPS
find_package(OpenMP COMPONENTS CXX)
set(POLYHEDRON_DIR ${CMAKE_CURRENT_SOURCE_DIR}/src/POLYHEDRON)

# The geometry kernel: plain C++17 + Eigen, no LAMMPS types (files named polyhedron_*), for the
# kernel tests and benchmarks; LAMMPS compiles the same files into itself.
file(GLOB KERNEL_SOURCES ${POLYHEDRON_DIR}/polyhedron_*.cpp)
add_library(polyhedron_kernel STATIC ${KERNEL_SOURCES})
target_include_directories(polyhedron_kernel PUBLIC ${POLYHEDRON_DIR})
target_include_directories(polyhedron_kernel PUBLIC ${CHOLMOD_INCLUDE_DIR})
target_link_libraries(polyhedron_kernel PUBLIC Eigen3::Eigen ${CHOLMOD_LIBRARY} ${SUITESPARSECONFIG_LIBRARY})
if(OpenMP_CXX_FOUND)
  target_link_libraries(polyhedron_kernel PUBLIC OpenMP::OpenMP_CXX)
endif()
target_compile_features(polyhedron_kernel PUBLIC cxx_std_17)
set_target_properties(polyhedron_kernel PROPERTIES CXX_EXTENSIONS OFF POSITION_INDEPENDENT_CODE ON)

# LAMMPS itself: register our style headers before the tree generates its style lists.
include(${LAMMPS_SOURCE_DIR}/cmake/Modules/StyleHeaderUtils.cmake)
RegisterStyles(${POLYHEDRON_DIR})
add_subdirectory(${LAMMPS_SOURCE_DIR}/cmake lammps)

file(GLOB PACKAGE_SOURCES ${POLYHEDRON_DIR}/*.cpp)
target_sources(lammps PRIVATE ${PACKAGE_SOURCES})
target_include_directories(lammps PRIVATE ${POLYHEDRON_DIR} ${CHOLMOD_INCLUDE_DIR})
target_link_libraries(lammps PRIVATE Eigen3::Eigen ${CHOLMOD_LIBRARY} ${SUITESPARSECONFIG_LIBRARY})
set_target_properties(lmp PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
include(cmake/InstalledPackages.cmake)
list_polyhedron_as_installed(${CMAKE_CURRENT_BINARY_DIR}/lammps/styles/lmpinstalledpkgs.h)

# the fits of a fix jam CSV file whose run has no restart file left (tools/jam_refit.cpp)
add_executable(jam_refit tools/jam_refit.cpp)
target_link_libraries(jam_refit PRIVATE polyhedron_kernel)
set_target_properties(jam_refit PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

if(POLYHEDRON_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(POLYHEDRON_BENCH)
  add_subdirectory(bench)
endif()
