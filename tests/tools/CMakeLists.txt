# The `poinsot` command line as users drive it: a real process, JSON Lines in and out.
add_executable(test_solve_cli test_solve_cli.cpp)
target_link_libraries(test_solve_cli PRIVATE poinsot::solver nlohmann_json::nlohmann_json GTest::gtest_main
                      poinsot::warnings)
target_include_directories(test_solve_cli PRIVATE ${PROJECT_SOURCE_DIR}/tests/solver)
target_compile_definitions(test_solve_cli PRIVATE POINSOT_BIN="$<TARGET_FILE:poinsot>"
                           POINSOT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(test_solve_cli poinsot)
set_property(DIRECTORY PROPERTY LABELS unit tools)
gtest_discover_tests(test_solve_cli DISCOVERY_TIMEOUT 60)

# The same with a vehicle, limits and "T_s": "min" (issue 11).
add_executable(test_solve_vehicle test_solve_vehicle.cpp)
target_link_libraries(test_solve_vehicle PRIVATE nlohmann_json::nlohmann_json Eigen3::Eigen GTest::gtest_main
                      poinsot::warnings)
target_compile_definitions(test_solve_vehicle PRIVATE POINSOT_BIN="$<TARGET_FILE:poinsot>")
add_dependencies(test_solve_vehicle poinsot)
gtest_discover_tests(test_solve_vehicle DISCOVERY_TIMEOUT 60)
