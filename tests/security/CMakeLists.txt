# DDS Security tests: authorised components fly the paper's manoeuvre, unauthorised participants get nothing.
# Each vendor on its own (plus one mixed case that documents the known failure), each test on its own domain id
# (201..205 Fast DDS, 211..215 Cyclone, 221 mixed), all with the project's loopback-only configuration.
# The PKI is made once per build tree by the fixture security.pki (scripts/make-test-pki.sh, nothing committed).
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)

set(POINSOT_TEST_PKI ${CMAKE_CURRENT_BINARY_DIR}/pki)

add_executable(security_probe security_probe.cpp)
target_link_libraries(security_probe PRIVATE poinsot::transport CLI11::CLI11 poinsot::warnings)

add_executable(test_security test_security.cpp ${CMAKE_CURRENT_SOURCE_DIR}/../integration/process.cpp)
target_include_directories(test_security PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../integration)
target_link_libraries(test_security PRIVATE GTest::gtest GTest::gtest_main nlohmann_json::nlohmann_json
                      poinsot::warnings)
target_compile_definitions(test_security PRIVATE POINSOT_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}"
                           POINSOT_TEST_OUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/out"
                           POINSOT_TEST_PKI="${POINSOT_TEST_PKI}"
                           POINSOT_PROBE="$<TARGET_FILE:security_probe>")
add_dependencies(test_security poinsot poinsot-planner poinsot-sim poinsot-monitor security_probe)

add_test(NAME security.make_pki COMMAND ${CMAKE_COMMAND} -E env bash ${PROJECT_SOURCE_DIR}/scripts/make-test-pki.sh
                                        ${POINSOT_TEST_PKI})
set_tests_properties(security.make_pki PROPERTIES LABELS "security" FIXTURES_SETUP security.pki TIMEOUT 120)

add_executable(test_security_options test_security_options.cpp)
target_link_libraries(test_security_options PRIVATE poinsot::transport GTest::gtest GTest::gtest_main poinsot::warnings)
target_compile_definitions(test_security_options PRIVATE POINSOT_TEST_PKI="${POINSOT_TEST_PKI}")
add_test(NAME security.options COMMAND test_security_options)
set_tests_properties(security.options PROPERTIES LABELS "security" FIXTURES_REQUIRED security.pki TIMEOUT 60)

function(poinsot_security_test name labels)
  add_test(NAME security.${name} COMMAND test_security --gtest_filter=Security.${name})
  set_tests_properties(security.${name} PROPERTIES LABELS "${labels}" FIXTURES_REQUIRED security.pki TIMEOUT 180)
endfunction()
foreach(vendor FastDds Cyclone)
  poinsot_security_test(FlightSecure${vendor} "security")
  poinsot_security_test(NoCredentialsGetNothing${vendor} "security")
  poinsot_security_test(ForeignCaGetsNothing${vendor} "security")
  poinsot_security_test(NoWriteGrantCannotRequest${vendor} "security")
endforeach()
poinsot_security_test(RefusalLoggedCyclone "security")
poinsot_security_test(RefusalSilentFastDds "security")
poinsot_security_test(MixedVendorSecureNotSupported "security;interop")
