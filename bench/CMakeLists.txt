find_package(benchmark REQUIRED)
find_library(QHULL_R_LIBRARY qhull_r REQUIRED)
add_executable(bench_overlap bench_overlap.cpp ${CMAKE_SOURCE_DIR}/tests/kernel/shape_corpus.cpp)
target_link_libraries(bench_overlap PRIVATE polyhedron_kernel benchmark::benchmark ${QHULL_R_LIBRARY})
target_compile_definitions(bench_overlap PRIVATE POLYHEDRON_POTENTIALS_DIR="${CMAKE_SOURCE_DIR}/potentials"
                           POLYHEDRON_EXAMPLES_DIR="${CMAKE_SOURCE_DIR}/examples/jam")

add_executable(bench_pair bench_pair.cpp)
target_link_libraries(bench_pair PRIVATE lammps Eigen3::Eigen benchmark::benchmark)
target_include_directories(bench_pair PRIVATE ${POLYHEDRON_DIR} ${CHOLMOD_INCLUDE_DIR})
target_compile_definitions(bench_pair PRIVATE POLYHEDRON_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

add_executable(accuracy_overlap accuracy_overlap.cpp ${CMAKE_SOURCE_DIR}/tests/kernel/shape_corpus.cpp)
target_link_libraries(accuracy_overlap PRIVATE polyhedron_kernel ${QHULL_R_LIBRARY})
target_compile_definitions(accuracy_overlap PRIVATE POLYHEDRON_POTENTIALS_DIR="${CMAKE_SOURCE_DIR}/potentials")

add_executable(kernel_exits kernel_exits.cpp ${CMAKE_SOURCE_DIR}/tests/kernel/shape_corpus.cpp)
target_link_libraries(kernel_exits PRIVATE polyhedron_kernel ${QHULL_R_LIBRARY})
target_compile_definitions(kernel_exits PRIVATE POLYHEDRON_POTENTIALS_DIR="${CMAKE_SOURCE_DIR}/potentials")
