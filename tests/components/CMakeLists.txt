# The components in one process on the inproc transport (labels unit;components): a flight with every component
# thread running, for the sanitizer builds (TSan cannot run the multi-process DDS tests: scripts/sanitize.sh).
find_package(nlohmann_json 3 REQUIRED)
add_executable(test_components_inproc test_components_inproc.cpp)
target_link_libraries(test_components_inproc PRIVATE poinsot_planner_component poinsot_sim_component
                      poinsot_monitor_component poinsot::client GTest::gtest_main poinsot::warnings)
add_test(NAME components.inproc_flight COMMAND test_components_inproc)
set_tests_properties(components.inproc_flight PROPERTIES LABELS "unit;components" TIMEOUT 120)
