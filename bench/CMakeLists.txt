
add_subdirectory(ipopt_peer)

# quasi_optimal: root finding alone and the whole solve() call (bench/README.md).
add_executable(bench_quasi_optimal bench_quasi_optimal.cpp)
target_include_directories(bench_quasi_optimal PRIVATE ${PROJECT_SOURCE_DIR}/tests/solver)
target_link_libraries(bench_quasi_optimal PRIVATE poinsot::solver benchmark::benchmark poinsot::warnings)

# Issue 15's solver targets on 1000 random cases, and the seed study (bench/run_solver_bench.sh).
add_executable(bench_solver_targets solver_targets.cpp)
target_include_directories(bench_solver_targets PRIVATE ${PROJECT_SOURCE_DIR}/tests/solver)
target_link_libraries(bench_solver_targets PRIVATE poinsot::solver poinsot::warnings)

# optimal next to quasi_optimal on the same cases (bench/README.md, section "optimal").
add_executable(bench_optimal bench_optimal.cpp)
target_include_directories(bench_optimal PRIVATE ${PROJECT_SOURCE_DIR}/tests/solver)
target_link_libraries(bench_optimal PRIVATE poinsot::solver benchmark::benchmark poinsot::warnings)

# optimal_torque and the minimum-T search (bench/README.md, section "optimal_torque").
add_executable(bench_dynamics bench_dynamics.cpp)
target_include_directories(bench_dynamics PRIVATE ${PROJECT_SOURCE_DIR}/tests/solver)
target_link_libraries(bench_dynamics PRIVATE poinsot::solver benchmark::benchmark poinsot::warnings)

# Bus benchmarks (bench/run_bus_bench.sh): raw DDS ping-pong per vendor pairing, and the 100-spacecraft load
# generator. Both need the DDS vendors, so only with the transport.
if(POINSOT_BUILD_TRANSPORT AND TARGET poinsot::transport)
  add_subdirectory(raw_pingpong)
  add_subdirectory(fleet_load)
endif()
