find_package(GTest REQUIRED)
include(GoogleTest)
find_library(QHULL_R_LIBRARY qhull_r REQUIRED)

# Kernel tests: no LAMMPS, qhull as the independent oracle.
add_executable(test_polyhedron_kernel
  kernel/shape_corpus.cpp kernel/test_polyhedron_shape.cpp kernel/test_polyhedron_overlap.cpp)
target_link_libraries(test_polyhedron_kernel PRIVATE polyhedron_kernel GTest::gtest_main GTest::gmock ${QHULL_R_LIBRARY})
target_compile_definitions(test_polyhedron_kernel PRIVATE POLYHEDRON_POTENTIALS_DIR="${CMAKE_SOURCE_DIR}/potentials")
gtest_discover_tests(test_polyhedron_kernel DISCOVERY_TIMEOUT 60)
