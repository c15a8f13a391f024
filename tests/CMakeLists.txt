find_package(GTest REQUIRED)
include(GoogleTest)
find_library(QHULL_R_LIBRARY qhull_r REQUIRED)

# Kernel tests: no LAMMPS, qhull as the independent oracle.
add_executable(test_polyhedron_kernel
  kernel/shape_corpus.cpp kernel/test_polyhedron_shape.cpp kernel/test_polyhedron_overlap.cpp
  kernel/test_polyhedron_fit.cpp kernel/test_polyhedron_rotation.cpp kernel/test_polyhedron_protocol.cpp
  kernel/test_polyhedron_hessian.cpp kernel/test_polyhedron_trust_region.cpp kernel/test_polyhedron_modes.cpp
  kernel/test_polyhedron_block_cache.cpp kernel/test_exact_sum.cpp)
target_link_libraries(test_polyhedron_kernel PRIVATE polyhedron_kernel GTest::gtest_main GTest::gmock ${QHULL_R_LIBRARY})
target_compile_definitions(test_polyhedron_kernel PRIVATE POLYHEDRON_POTENTIALS_DIR="${CMAKE_SOURCE_DIR}/potentials")
gtest_discover_tests(test_polyhedron_kernel DISCOVERY_TIMEOUT 60)

# Style tests: a real LAMMPS library instance per test.
add_executable(test_polyhedron_styles lammps/test_main.cpp lammps/test_atom_style_polyhedron.cpp
  lammps/test_core_orientation.cpp lammps/test_pair_polyhedron_overlap.cpp lammps/test_fix_jam.cpp
  lammps/test_torque_harness.cpp lammps/test_min_polyhedron.cpp lammps/test_command_fuzz.cpp
  lammps/test_normal_modes.cpp)
target_link_libraries(test_polyhedron_styles PRIVATE lammps Eigen3::Eigen GTest::gtest GTest::gmock)
target_include_directories(test_polyhedron_styles PRIVATE ${POLYHEDRON_DIR} ${CHOLMOD_INCLUDE_DIR})
target_compile_definitions(test_polyhedron_styles PRIVATE POLYHEDRON_POTENTIALS_DIR="${CMAKE_SOURCE_DIR}/potentials"
  POLYHEDRON_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
set(STYLE_TEST_DIR ${CMAKE_CURRENT_BINARY_DIR}/style_tests)
file(MAKE_DIRECTORY ${STYLE_TEST_DIR})
gtest_discover_tests(test_polyhedron_styles WORKING_DIRECTORY ${STYLE_TEST_DIR} DISCOVERY_TIMEOUT 60)

# polyhedron/newton's broadcasts after rank 0's factorizations: MPI_Bcast's data, waiting ranks asleep.
find_package(MPI REQUIRED COMPONENTS CXX)
add_executable(test_broadcast_asleep mpi/test_broadcast_asleep.cpp)
target_link_libraries(test_broadcast_asleep PRIVATE MPI::MPI_CXX)
target_include_directories(test_broadcast_asleep PRIVATE ${POLYHEDRON_DIR})
add_test(NAME BroadcastAsleep.SameDataAndTheWaitingRankSleeps
  COMMAND mpirun --oversubscribe -np 2 $<TARGET_FILE:test_broadcast_asleep>)
# Open MPI refuses root without these (the shell-script tests set them the same way)
set_tests_properties(BroadcastAsleep.SameDataAndTheWaitingRankSleeps PROPERTIES
  ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")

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

# pair_style polyhedron/overlap ... reproducible yes: fix jam and a relaxation, the same bits on 1-4 ranks.
add_test(NAME ReproducibleSums.BitwiseOnAnyRankCount
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/lammps/reproducible_ranks.sh $<TARGET_FILE:lmp>
          ${CMAKE_CURRENT_SOURCE_DIR}/lammps ${CMAKE_SOURCE_DIR}/potentials
          ${CMAKE_CURRENT_BINARY_DIR}/reproducible_ranks)

# Structure analysis tool (g(r), F(r), nematic S) on packings with known answers.
add_test(NAME StructureTool.KnownPackings
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/tools/test_structure.py ${CMAKE_SOURCE_DIR})

# jam_refit reproduces fix jam's fits from the CSV files of the examples.
add_test(NAME JamRefit.ReproducesTheFitsFixJamWrote
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/tools/test_jam_refit.py ${CMAKE_SOURCE_DIR} $<TARGET_FILE:jam_refit>)

# bench/scale/state_times.py: a jam run's time per state, against the examples' CSV files and logs.
add_test(NAME StateTimes.AgreesWithFixJamsCsv
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/tools/test_state_times.py ${CMAKE_SOURCE_DIR})

# The ensemble study driver in quick mode: run, kill -9 and resume, report (doc/study).
add_test(NAME StudyDriver.QuickModeEndToEnd
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/tools/test_study.py ${CMAKE_SOURCE_DIR})
set_tests_properties(StudyDriver.QuickModeEndToEnd PROPERTIES PROCESSORS 2 ENVIRONMENT PYTHONDONTWRITEBYTECODE=1)

# LAMMPS's own force-style test program (from the LAMMPS tree, built against Debian's GoogleTest and
# libyaml instead of the copies the tree would download) on pair_style polyhedron/overlap: energies,
# forces and stress for newton on/off, a fix nve run, restart, data file and nofdotr.
find_path(YAML_INCLUDE_DIR yaml.h REQUIRED)
find_library(YAML_LIBRARY yaml REQUIRED)
set(FORCE_STYLES ${LAMMPS_SOURCE_DIR}/unittest/force-styles)
add_executable(test_pair_style ${FORCE_STYLES}/test_pair_style.cpp ${FORCE_STYLES}/yaml_writer.cpp
  ${FORCE_STYLES}/error_stats.cpp ${FORCE_STYLES}/test_config_reader.cpp ${FORCE_STYLES}/test_main.cpp)
target_compile_definitions(test_pair_style PRIVATE TEST_INPUT_FOLDER=${CMAKE_CURRENT_SOURCE_DIR}/force-styles)
target_include_directories(test_pair_style PRIVATE ${FORCE_STYLES} ${YAML_INCLUDE_DIR})
target_link_libraries(test_pair_style PRIVATE lammps GTest::gmock GTest::gtest ${YAML_LIBRARY})
set(HARNESS_DIR ${CMAKE_CURRENT_BINARY_DIR}/force_styles)
file(MAKE_DIRECTORY ${HARNESS_DIR})
add_test(NAME LammpsForceStyleHarness.PairPolyhedronOverlap
  COMMAND test_pair_style ${CMAKE_CURRENT_SOURCE_DIR}/force-styles/pair-polyhedron_overlap.yaml
  WORKING_DIRECTORY ${HARNESS_DIR})

# LAMMPS's Python module from the tree, on the shared library, with Debian's python3 and numpy.
if(BUILD_SHARED_LIBS)
  add_test(NAME Python.TwoParticleScene
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/python/test_two_particles.py ${CMAKE_SOURCE_DIR})
  set_tests_properties(Python.TwoParticleScene PROPERTIES
    ENVIRONMENT "PYTHONPATH=${LAMMPS_SOURCE_DIR}/python;LD_LIBRARY_PATH=$<TARGET_FILE_DIR:lammps>;PYTHONDONTWRITEBYTECODE=1")
endif()

# The other route: POLYHEDRON installed as a package into a second, plain copy of the LAMMPS tree
# and built there with -D PKG_POLYHEDRON=on (a whole LAMMPS build: minutes the first time, then
# ccache's). It runs alone so that it has both cores.
add_test(NAME PackageRoute.PkgPolyhedronOn
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/package_route.sh ${LAMMPS_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/package_route)
set_tests_properties(PackageRoute.PkgPolyhedronOn PROPERTIES RUN_SERIAL TRUE TIMEOUT 3600)

# fix jam killed with SIGKILL at three points and resumed: the same CSV and JSON, byte for byte.
add_test(NAME FixJam.ResumeAfterKill9
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/lammps/kill_resume.sh $<TARGET_FILE:lmp> ${CMAKE_CURRENT_SOURCE_DIR}/lammps
          ${CMAKE_SOURCE_DIR}/potentials ${CMAKE_CURRENT_BINARY_DIR}/kill_resume)

# Errors reach a user whose output is redirected, on 1 and 2 ranks.
add_test(NAME Errors.VisibleWithRedirectedOutput
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/lammps/error_visibility.sh $<TARGET_FILE:lmp> ${CMAKE_SOURCE_DIR}/potentials
          ${CMAKE_CURRENT_BINARY_DIR}/error_visibility)
