# Multi-process tests: real planner, sim, monitor and `poinsot request` processes on localhost.
# Each test has its own DDS domain id (181..188 and 135..138 here, 190..199 and 139, 140 for test_faults) so that ctest -j runs them in parallel; all use the project's
# loopback-only configuration. Labels: integration; interop where vendors are mixed.
find_package(nlohmann_json 3 REQUIRED)

add_executable(test_components test_components.cpp process.cpp)
target_link_libraries(test_components PRIVATE GTest::gtest GTest::gtest_main nlohmann_json::nlohmann_json
                      poinsot::warnings)
target_compile_definitions(test_components PRIVATE POINSOT_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}"
                           POINSOT_TEST_OUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/out")
add_dependencies(test_components poinsot poinsot-planner poinsot-sim poinsot-monitor)

function(poinsot_component_test name labels)
  add_test(NAME integration.${name} COMMAND test_components --gtest_filter=Components.${name})
  set_tests_properties(integration.${name} PROPERTIES LABELS "${labels}" TIMEOUT 180)
endfunction()
poinsot_component_test(FlightAllFastDds "integration")
poinsot_component_test(FlightAllCyclone "integration")
poinsot_component_test(FlightFastPlannerCycloneSimMonitor "integration;interop")
poinsot_component_test(FlightCyclonePlannerFastSimMonitor "integration;interop")
poinsot_component_test(BadRequestRejectedPlannerKeepsServing "integration")
poinsot_component_test(PlannerKilledAndRestartedAnswersEveryRequest "integration")
poinsot_component_test(BurstOfThousandRequests "integration")
poinsot_component_test(LateStartingSimFliesCurrentProfile "integration")
# Issue 11: a vehicle, a torque limit and minimum T, flown by the rigid-body sim (domains 135..138).
poinsot_component_test(RigidBodyMinTFastDds "integration")
poinsot_component_test(RigidBodyMinTCyclone "integration")
poinsot_component_test(RigidBodyMinTFastPlannerCycloneSimMonitor "integration;interop")
poinsot_component_test(RigidBodyMinTCyclonePlannerFastSimMonitor "integration;interop")

# Deployment (docs/deploy.md): cmake --install, then find_package(Poinsot COMPONENTS solver transport) from a separate
# project; the installed planner run as its systemd unit says and `poinsot request` from the installed tree (domain
# 230); cpack -G DEB and the packages' file lists and dependencies.
foreach(_part find_package run package)
  add_test(NAME install.${_part}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install/check_install.sh ${_part} ${CMAKE_BINARY_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/install-check-${_part})
  # One at a time: each installs the same build tree (cmake --install, or cpack's own install), which writes the
  # build tree's install_manifest.txt; install.package failed once when run beside the others (ctest -j2).
  set_tests_properties(install.${_part} PROPERTIES LABELS "install" TIMEOUT 600
                                                   RESOURCE_LOCK poinsot_build_tree_install)
endforeach()

# Hardening (issue 6): bad input over the bus and component faults, against real processes (domains 190..199).
# The test process is itself a DDS requester (Cyclone, loopback-only config), hence the transport link.
add_executable(test_faults test_faults.cpp process.cpp)
target_link_libraries(test_faults PRIVATE poinsot::client GTest::gtest GTest::gtest_main nlohmann_json::nlohmann_json
                      poinsot::transport poinsot::warnings)
target_compile_definitions(test_faults PRIVATE POINSOT_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}"
                           POINSOT_TEST_OUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/out")
target_include_directories(test_faults PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
add_dependencies(test_faults poinsot poinsot-planner poinsot-sim poinsot-monitor)
function(poinsot_fault_test name labels)
  add_test(NAME integration.${name} COMMAND test_faults --gtest_filter=Faults.${name})
  set_tests_properties(integration.${name} PROPERTIES LABELS "${labels}" TIMEOUT 180)
endfunction()
poinsot_fault_test(BadInputMatrixOverTheBus "integration")
poinsot_fault_test(SimKilledMidManeuverFliesProfileAgain "integration")
poinsot_fault_test(PlannerRetiresOldStatuses "integration")
poinsot_fault_test(PlannerRetiresUnderBurstFastdds "integration")
poinsot_fault_test(PlannerRetiresUnderBurstCyclonedds "integration")
# The worker pool (worker_threads 2) under a 360-request fleet burst, per vendor (domains 139, 140).
poinsot_fault_test(PlannerPoolKeepsEachSpacecraftsOrderCyclonedds "integration")
poinsot_fault_test(PlannerPoolKeepsEachSpacecraftsOrderFastdds "integration")
# A requester that stays alive ends its answered requests' instances (docs/planner.md "Limits"; domains 141, 142).
poinsot_fault_test(LiveRequesterEndsItsRequestsFastdds "integration")
poinsot_fault_test(LiveRequesterEndsItsRequestsCyclonedds "integration")
# A 300-request burst loads both cores for a second or two: alone, so that it does not starve the best-effort
# telemetry of the flight tests running beside it.
set_tests_properties(integration.PlannerRetiresUnderBurstFastdds integration.PlannerRetiresUnderBurstCyclonedds
                     integration.PlannerPoolKeepsEachSpacecraftsOrderCyclonedds
                     integration.PlannerPoolKeepsEachSpacecraftsOrderFastdds
                     integration.LiveRequesterEndsItsRequestsFastdds integration.LiveRequesterEndsItsRequestsCyclonedds
                     PROPERTIES RUN_SERIAL TRUE)

