# Solver tests. One executable per file; every test carries the labels `unit` and `solver` (a directory
# property: gtest_discover_tests cannot pass a list-valued LABELS).
set_property(DIRECTORY PROPERTY LABELS unit solver)

function(poinsot_solver_test name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE poinsot::solver poinsot::warnings GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

file(GLOB _solver_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(_t IN LISTS _solver_tests)
  get_filename_component(_name ${_t} NAME_WE)
  poinsot_solver_test(${_name})
endforeach()
