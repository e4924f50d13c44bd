# Operations (issue 13 items 3-5: events, honest health, strict parameters) against real component processes over
# real DDS on localhost, loopback-only configuration. Domains 120..126 here (131..134: the event topic's wire tests in
# tests/transport). Label `operations` (with the tester suite tester.operations, tests/tester).
find_package(nlohmann_json 3 REQUIRED)
find_package(CycloneDDS REQUIRED)

# The test process is a DDS participant (poinsot::transport) and, for the foreign-schema tests, a raw Cyclone writer:
# hence the Cyclone backend's private mapping header and generated types, as the mapping unit tests use them.
add_executable(test_operations test_operations.cpp ${PROJECT_SOURCE_DIR}/tests/integration/process.cpp)
target_include_directories(test_operations PRIVATE ${PROJECT_SOURCE_DIR}/tests/integration)
target_include_directories(test_operations SYSTEM PRIVATE ${POINSOT_ROOT}/transport
                           $<TARGET_PROPERTY:poinsot_transport_cyclonedds,INTERFACE_INCLUDE_DIRECTORIES>)
target_link_libraries(test_operations PRIVATE poinsot::transport CycloneDDS::ddsc GTest::gtest GTest::gtest_main
                      nlohmann_json::nlohmann_json poinsot::warnings)
target_compile_definitions(test_operations PRIVATE POINSOT_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}"
                           POINSOT_TEST_OUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/out" POINSOT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(test_operations poinsot-planner poinsot-sim poinsot-monitor poinsot_cyclone_idl_generate)

function(poinsot_operations_test name)
  add_test(NAME operations.${name} COMMAND test_operations --gtest_filter=Operations.${name})
  set_tests_properties(operations.${name} PROPERTIES LABELS "operations" TIMEOUT 120)
endfunction()
poinsot_operations_test(StuckWorkerDegradedFastdds)                    # domain 120
poinsot_operations_test(StuckWorkerDegradedCyclonedds)                 # 121
poinsot_operations_test(ForeignSchemaCountedAndRaisedOnceFastdds)      # 122 (raw writer: Cyclone, so interop)
poinsot_operations_test(ForeignSchemaCountedAndRaisedOnceCyclonedds)   # 123
poinsot_operations_test(UnknownYamlKeyStopsEachComponentAtStartUp)     # 124 (refused before any participant)
poinsot_operations_test(YamlOutOfRangeValueRejectedLikeTheFlag)        # 125 (likewise)
poinsot_operations_test(LateMonitorPrintsConfigurationAndRejectionEvents)  # 126 (Cyclone components, Fast monitor)
poinsot_operations_test(PagesHelpAndConfigFilesListExactlyTheDeclaredKeys)  # no DDS (--help)
set_tests_properties(operations.ForeignSchemaCountedAndRaisedOnceFastdds
                     operations.LateMonitorPrintsConfigurationAndRejectionEvents PROPERTIES LABELS "operations;interop")
