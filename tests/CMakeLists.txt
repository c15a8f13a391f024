find_package(GTest REQUIRED)
include(GoogleTest)
find_library(QHULL_R_LIBRARY qhull_r REQUIRED)

# Kernel tests: no LAMMPS, qhull as the independent oracle.
add_executable(test_polyhedron_kernel
  kernel/shape_corpus.cpp kernel/test_polyhedron_shape.cpp kernel/test_polyhedron_overlap.cpp
  kernel/test_polyhedron_fit.cpp kernel/test_polyhedron_rotation.cpp kernel/test_polyhedron_protocol.cpp)
target_link_libraries(test_polyhedron_kernel PRIVATE polyhedron_kernel GTest::gtest_main GTest::gmock ${QHULL_R_LIBRARY})
target_compile_definitions(test_polyhedron_kernel PRIVATE POLYHEDRON_POTENTIALS_DIR="${CMAKE_SOURCE_DIR}/potentials")
gtest_discover_tests(test_polyhedron_kernel DISCOVERY_TIMEOUT 60)

# Style tests: a real LAMMPS library instance per test.
add_executable(test_polyhedron_styles lammps/test_main.cpp lammps/test_atom_style_polyhedron.cpp
  lammps/test_pair_polyhedron_overlap.cpp lammps/test_fix_jam.cpp)
target_link_libraries(test_polyhedron_styles PRIVATE lammps GTest::gtest GTest::gmock)
target_include_directories(test_polyhedron_styles PRIVATE ${POLYHEDRON_DIR})
target_compile_definitions(test_polyhedron_styles PRIVATE POLYHEDRON_POTENTIALS_DIR="${CMAKE_SOURCE_DIR}/potentials"
  POLYHEDRON_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
set(STYLE_TEST_DIR ${CMAKE_CURRENT_BINARY_DIR}/style_tests)
file(MAKE_DIRECTORY ${STYLE_TEST_DIR})
gtest_discover_tests(test_polyhedron_styles WORKING_DIRECTORY ${STYLE_TEST_DIR} DISCOVERY_TIMEOUT 60)

# The same answer on any number of ranks: identical write_data output on 1, 2 and 4 ranks.
add_test(NAME AtomStylePolyhedron.RankInvariance
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/lammps/rank_invariance.sh $<TARGET_FILE:lmp>
          ${CMAKE_CURRENT_SOURCE_DIR}/lammps/in.random_start ${CMAKE_CURRENT_SOURCE_DIR}/lammps/in.rank_invariance ${CMAKE_SOURCE_DIR}/potentials
          ${CMAKE_CURRENT_BINARY_DIR}/rank_invariance 1 2 4)

# Pair style on 1-4 ranks: run 0 forces/torques, 30 CG iterations, a relaxed crystal.
add_test(NAME PairPolyhedronOverlap.RankInvariance
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/lammps/pair_ranks.sh $<TARGET_FILE:lmp>
          ${CMAKE_CURRENT_SOURCE_DIR}/lammps ${CMAKE_SOURCE_DIR}/potentials
          ${CMAKE_CURRENT_BINARY_DIR}/pair_ranks 1 2 3 4)

# Structure analysis tool (g(r), F(r), nematic S) on packings with known answers.
add_test(NAME StructureTool.KnownPackings
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/tools/test_structure.py ${CMAKE_SOURCE_DIR})
