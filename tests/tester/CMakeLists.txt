# Tester suites (label `tester`): each component's core driven without a participant, every output recorded and
# asserted on as a history (tester.hpp). One suite per component.
add_executable(test_planner_tester test_planner_tester.cpp)
target_include_directories(test_planner_tester PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(test_planner_tester PRIVATE poinsot_planner_component GTest::gtest_main poinsot::warnings)
add_test(NAME tester.planner COMMAND test_planner_tester)
set_tests_properties(tester.planner PROPERTIES LABELS "unit;tester" TIMEOUT 300)

add_executable(test_monitor_tester test_monitor_tester.cpp)
target_include_directories(test_monitor_tester PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(test_monitor_tester PRIVATE poinsot_monitor_component GTest::gtest_main poinsot::warnings)
add_test(NAME tester.monitor COMMAND test_monitor_tester)
set_tests_properties(tester.monitor PROPERTIES LABELS "unit;tester" TIMEOUT 300)

add_executable(test_sim_tester test_sim_tester.cpp)
target_include_directories(test_sim_tester PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(test_sim_tester PRIVATE poinsot_sim_component GTest::gtest_main poinsot::warnings)
add_test(NAME tester.sim COMMAND test_sim_tester)
set_tests_properties(tester.sim PROPERTIES LABELS "unit;tester" TIMEOUT 300)

# Operations (issue 13 items 3-5): watchdog, event table (against docs/events.md), event log, parameter checks, and
# the planner on the inproc bus turning degraded and back. Inproc domains 31, 32 (no DDS).
add_executable(test_operations_tester test_operations_tester.cpp)
target_include_directories(test_operations_tester PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/tests/support)
target_compile_definitions(test_operations_tester PRIVATE POINSOT_EVENTS_DOC="${PROJECT_SOURCE_DIR}/docs/events.md")
target_link_libraries(test_operations_tester PRIVATE poinsot_planner_component GTest::gtest_main poinsot::warnings)
add_test(NAME tester.operations COMMAND test_operations_tester)
set_tests_properties(tester.operations PROPERTIES LABELS "unit;tester;operations" TIMEOUT 300)
