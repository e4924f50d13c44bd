
add_subdirectory(ipopt_peer)

# quasi_optimal: root finding alone and the whole solve() call (bench/README.md).
add_executable(bench_quasi_optimal bench_quasi_optimal.cpp)
target_include_directories(bench_quasi_optimal PRIVATE ${PROJECT_SOURCE_DIR}/tests/solver)
target_link_libraries(bench_quasi_optimal PRIVATE poinsot::solver benchmark::benchmark poinsot::warnings)

# optimal next to quasi_optimal on the same cases (bench/README.md, section "optimal").
add_executable(bench_optimal bench_optimal.cpp)
target_include_directories(bench_optimal PRIVATE ${PROJECT_SOURCE_DIR}/tests/solver)
target_link_libraries(bench_optimal PRIVATE poinsot::solver benchmark::benchmark poinsot::warnings)
