# POLYHEDRON package module for a LAMMPS tree: tools/install_package.sh copies it to
# cmake/Modules/Packages/POLYHEDRON.cmake; LAMMPS includes it when PKG_POLYHEDRON is on.
# The package's sources are in src/POLYHEDRON; it needs Eigen 3.3 (headers only), found the way
# LAMMPS's MACHDYN package finds it.
find_package(Eigen3 3.3 NO_MODULE)
if(NOT EIGEN3_FOUND)
  message(FATAL_ERROR "The POLYHEDRON package needs Eigen3 (Debian: libeigen3-dev); "
                      "help CMake find it with -DEigen3_DIR=<dir holding Eigen3Config.cmake>")
endif()
mark_as_advanced(Eigen3_DIR)
target_link_libraries(lammps PRIVATE Eigen3::Eigen)
# CHOLMOD (SuiteSparse) factors polyhedron/newton's sparse Hessians (Debian: libsuitesparse-dev)
find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse)
find_library(CHOLMOD_LIBRARY cholmod)
find_library(SUITESPARSECONFIG_LIBRARY suitesparseconfig)
if(NOT CHOLMOD_INCLUDE_DIR OR NOT CHOLMOD_LIBRARY OR NOT SUITESPARSECONFIG_LIBRARY)
  message(FATAL_ERROR "The POLYHEDRON package needs CHOLMOD (Debian: libsuitesparse-dev)")
endif()
target_include_directories(lammps PRIVATE ${CHOLMOD_INCLUDE_DIR})
target_link_libraries(lammps PRIVATE ${CHOLMOD_LIBRARY} ${SUITESPARSECONFIG_LIBRARY})
