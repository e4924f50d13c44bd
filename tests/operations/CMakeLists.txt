# Operations (issue 13 items 3-5: events, honest health, strict parameters) against real component processes over
# real DDS on localhost, loopback-only configuration. Domains 120..126 here (131..134: the event topic's wire tests in
# tests/transport). Label `operations` (with the tester suite tester.operations, tests/tester).
find_package(nlohmann_json 3 REQUIRED)
find_package(CycloneDDS REQUIRED)

# The test process is a DDS participant (poinsot::transport) and, for the foreign-schema tests, a raw Cyclone writer:
# hence the Cyclone backend's private mapping header and generated types, as the mapping unit tests use them.
add_executable(test_health test_health.cpp ${PROJECT_SOURCE_DIR}/tests/integration/process.cpp)
target_include_directories(test_health PRIVATE ${PROJECT_SOURCE_DIR}/tests/integration ${PROJECT_SOURCE_DIR}/tests/support)
target_include_directories(test_health SYSTEM PRIVATE ${POINSOT_ROOT}/transport
                           $<TARGET_PROPERTY:poinsot_transport_cyclonedds,INTERFACE_INCLUDE_DIRECTORIES>)
target_link_libraries(test_health PRIVATE poinsot::transport CycloneDDS::ddsc GTest::gtest GTest::gtest_main
                      nlohmann_json::nlohmann_json poinsot::warnings)
target_compile_definitions(test_health PRIVATE POINSOT_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}"
                           POINSOT_TEST_OUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/out" POINSOT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(test_health poinsot-planner poinsot-sim poinsot-monitor poinsot_cyclone_idl_generate)

function(poinsot_health_test name)
  add_test(NAME operations.${name} COMMAND test_health --gtest_filter=Operations.${name})
  set_tests_properties(operations.${name} PROPERTIES LABELS "operations" TIMEOUT 120)
endfunction()
poinsot_health_test(StuckWorkerDegradedFastdds)                    # domain 120
poinsot_health_test(StuckWorkerDegradedCyclonedds)                 # 121
poinsot_health_test(ForeignSchemaCountedAndRaisedOnceFastdds)      # 122 (raw writer: Cyclone, so interop)
poinsot_health_test(ForeignSchemaCountedAndRaisedOnceCyclonedds)   # 123
poinsot_health_test(UnknownYamlKeyStopsEachComponentAtStartUp)     # 124 (refused before any participant)
poinsot_health_test(YamlOutOfRangeValueRejectedLikeTheFlag)        # 125 (likewise)
poinsot_health_test(LateMonitorPrintsConfigurationAndRejectionEvents)  # 126 (Cyclone components, Fast monitor)
poinsot_health_test(PagesHelpAndConfigFilesListExactlyTheDeclaredKeys)  # no DDS (--help)
set_tests_properties(operations.ForeignSchemaCountedAndRaisedOnceFastdds
                     operations.LateMonitorPrintsConfigurationAndRejectionEvents PROPERTIES LABELS "operations;interop")

# Operations (issue 13 items 1-2: mission clock, stale-epoch refusal, cancel / abort, sequencing), against real processes
# (domains 109..118; 105..108 are the operations topics' wire tests in tests/transport). The test process reads
# telemetry itself (poinsot::transport), hence the transport link.
add_executable(test_commands test_commands.cpp ${PROJECT_SOURCE_DIR}/tests/integration/process.cpp)
target_include_directories(test_commands PRIVATE ${PROJECT_SOURCE_DIR}/tests/integration)
target_link_libraries(test_commands PRIVATE GTest::gtest GTest::gtest_main nlohmann_json::nlohmann_json
                      poinsot::transport poinsot::warnings)
target_compile_definitions(test_commands PRIVATE POINSOT_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}"
                           POINSOT_TEST_OUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/out")
add_dependencies(test_commands poinsot poinsot-planner poinsot-sim poinsot-monitor)
function(poinsot_commands_test name labels)
  add_test(NAME operations.${name} COMMAND test_commands --gtest_filter=Operations.${name})
  set_tests_properties(operations.${name} PROPERTIES LABELS "${labels}" TIMEOUT 180)
endfunction()
foreach(_vendor Fastdds Cyclonedds)
  poinsot_commands_test(StaleEpochRejected${_vendor} "operations")
  poinsot_commands_test(AsapEpochPlannedAtNowPlusLead${_vendor} "operations")
  poinsot_commands_test(CancelBeforeFlightAndAbortMidFlight${_vendor} "operations")
  poinsot_commands_test(SequencedManoeuvresBackToBack${_vendor} "operations")
endforeach()
poinsot_commands_test(ReplanFromTelemetryMidManoeuvre "operations;interop")
# The flights at 2x and 10x real time must see their commands and telemetry in time: alone, so that a parallel
# test's load cannot delay an abort past the flight's end (seen at ctest -j 2 on a loaded machine).
set_tests_properties(operations.CancelBeforeFlightAndAbortMidFlightFastdds operations.CancelBeforeFlightAndAbortMidFlightCyclonedds
                     operations.SequencedManoeuvresBackToBackFastdds operations.SequencedManoeuvresBackToBackCyclonedds
                     operations.ReplanFromTelemetryMidManoeuvre PROPERTIES RUN_SERIAL TRUE)
