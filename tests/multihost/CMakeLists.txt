# Multi-host tests (label multihost; docs/deploy.md): the components on four hosts made of network namespaces
# (netns.sh), over UDP with the network variants of the DDS configuration. Domains 224..229, 231, 232, one test bed
# (namespace prefix pmh<domain>) per test; 228 and 229 with DDS Security (their own test PKI, fixture
# multihost.pki; the shipped governance covers domains 0..230). Need root for `ip netns`; skipped with the reason
# otherwise.
add_executable(test_multihost test_multihost.cpp ${PROJECT_SOURCE_DIR}/tests/integration/process.cpp)
target_include_directories(test_multihost PRIVATE ${PROJECT_SOURCE_DIR}/tests/integration)
target_link_libraries(test_multihost PRIVATE GTest::gtest GTest::gtest_main nlohmann_json::nlohmann_json
                      poinsot::warnings)
target_compile_definitions(test_multihost PRIVATE POINSOT_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}"
                           POINSOT_TEST_OUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/out"
                           POINSOT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           POINSOT_NETWORK_CONFIG_DIR="${POINSOT_NETWORK_CONFIG_DIR}"
                           POINSOT_TEST_PKI="${CMAKE_CURRENT_BINARY_DIR}/pki")
add_dependencies(test_multihost poinsot poinsot-planner poinsot-sim poinsot-monitor)

function(poinsot_multihost_test name)
  add_test(NAME multihost.${name} COMMAND test_multihost --gtest_filter=Multihost.${name})
  # gtest exits 0 on GTEST_SKIP; the marker it prints makes CTest report the test as skipped, not passed.
  set_tests_properties(multihost.${name} PROPERTIES LABELS "multihost" TIMEOUT 240
                       SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]")
endfunction()
add_test(NAME multihost.make_pki COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/make-test-pki.sh
                                          ${CMAKE_CURRENT_BINARY_DIR}/pki)
set_tests_properties(multihost.make_pki PROPERTIES LABELS "multihost" FIXTURES_SETUP multihost.pki TIMEOUT 120)
poinsot_multihost_test(FlightFastDdsUnicast)
poinsot_multihost_test(FlightCycloneUnicast)
poinsot_multihost_test(FlightMixedUnicast)
poinsot_multihost_test(FlightMixedMulticast)
poinsot_multihost_test(FlightSecureFastDdsUnicast)
poinsot_multihost_test(FlightSecureCycloneMulticast)
set_tests_properties(multihost.FlightSecureFastDdsUnicast multihost.FlightSecureCycloneMulticast
                     PROPERTIES FIXTURES_REQUIRED multihost.pki)
poinsot_multihost_test(PlannerCutOffMidBurstFastDds)
poinsot_multihost_test(PlannerCutOffMidBurstCyclone)
# The bursts and the timing of the cut (lost liveliness after 3 s, back before the 10 s lease) want the cores.
set_tests_properties(multihost.PlannerCutOffMidBurstFastDds multihost.PlannerCutOffMidBurstCyclone
                     PROPERTIES RUN_SERIAL TRUE)
