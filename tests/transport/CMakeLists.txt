# Transport tests. Unit tests (mappings, bounds, inproc) run in one process; the wire tests start two real
# poinsot-transport-probe processes on localhost, over real Fast DDS / Cyclone DDS with the project's loopback-only
# configuration. Each DDS test has its own domain id (60..104 are reserved for these tests), so ctest -j works.
find_package(fastcdr REQUIRED)
find_package(fastrtps REQUIRED)
find_package(CycloneDDS REQUIRED)
find_package(nlohmann_json REQUIRED)

add_library(poinsot_transport_test_support STATIC support/samples.cpp)
target_include_directories(poinsot_transport_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(poinsot_transport_test_support PUBLIC poinsot::transport nlohmann_json::nlohmann_json
                      PRIVATE poinsot::warnings)

add_executable(poinsot-transport-probe probe.cpp)
target_link_libraries(poinsot-transport-probe PRIVATE poinsot_transport_test_support poinsot::warnings)

add_executable(poinsot_transport_wire_check wire_check.cpp)
target_link_libraries(poinsot_transport_wire_check PRIVATE poinsot_transport_test_support poinsot::warnings)

# Mapping tests need the generated types of both vendors, which the backends keep private.
add_executable(poinsot_transport_unit_tests test_mapping.cpp test_messages.cpp test_inproc.cpp test_topic_traits.cpp)
target_compile_definitions(poinsot_transport_unit_tests PRIVATE POINSOT_IDL_FILE="${POINSOT_ROOT}/idl/poinsot.idl")
# Mapping tests include the backends' private headers and generated types; the code itself is in poinsot::transport.
set(_backend_includes $<TARGET_PROPERTY:poinsot_transport_fastdds,INTERFACE_INCLUDE_DIRECTORIES>
    $<TARGET_PROPERTY:poinsot_transport_cyclonedds,INTERFACE_INCLUDE_DIRECTORIES>)
target_include_directories(poinsot_transport_unit_tests SYSTEM PRIVATE ${POINSOT_ROOT}/transport ${_backend_includes})
target_link_libraries(poinsot_transport_unit_tests PRIVATE poinsot_transport_test_support poinsot::profile_codec fastrtps
                      fastcdr CycloneDDS::ddsc GTest::gtest_main poinsot::warnings)
# One ctest per binary: gtest_discover_tests (CMake 3.25) cannot pass a two-label list through.
add_test(NAME transport.unit COMMAND poinsot_transport_unit_tests)
set_tests_properties(transport.unit PROPERTIES LABELS "unit;transport" TIMEOUT 60)

add_executable(poinsot_transport_fastdds_profile_test test_fastdds_profiles.cpp)
target_include_directories(poinsot_transport_fastdds_profile_test SYSTEM PRIVATE
                           $<TARGET_PROPERTY:poinsot_transport_fastdds,INTERFACE_INCLUDE_DIRECTORIES>)
target_compile_definitions(poinsot_transport_fastdds_profile_test PRIVATE
                           POINSOT_FASTDDS_PROFILES="${POINSOT_ROOT}/config/fastdds_profiles.xml")
target_link_libraries(poinsot_transport_fastdds_profile_test PRIVATE poinsot::transport fastrtps fastcdr
                      GTest::gtest_main poinsot::warnings)
add_test(NAME transport.fastdds_profiles_match_table COMMAND poinsot_transport_fastdds_profile_test)
set_tests_properties(transport.fastdds_profiles_match_table PROPERTIES LABELS "transport" TIMEOUT 60
                     ENVIRONMENT "POINSOT_TEST_DOMAIN=99")

add_dependencies(poinsot_transport_unit_tests poinsot_fastdds_types poinsot_cyclone_idl_generate)
add_dependencies(poinsot_transport_fastdds_profile_test poinsot_fastdds_types)

set(_pairs fastdds:fastdds cyclonedds:cyclonedds fastdds:cyclonedds cyclonedds:fastdds)
set(_domain 60)
function(poinsot_wire_test scenario pair topic count)
  string(REPLACE ":" ";" _wr ${pair})
  list(GET _wr 0 _w)
  list(GET _wr 1 _r)
  set(_name transport.${scenario}.${_w}_to_${_r}.${topic})
  add_test(NAME ${_name}
           COMMAND poinsot_transport_wire_check --probe $<TARGET_FILE:poinsot-transport-probe> --scenario ${scenario}
                   --writer ${_w} --reader ${_r} --topic ${topic} --domain ${_domain} --count ${count})
  if(_w STREQUAL _r)
    set(_labels "transport")
  else()
    set(_labels "transport;interop")
  endif()
  set_tests_properties(${_name} PROPERTIES LABELS "${_labels}" TIMEOUT 90 FIXTURES_REQUIRED transport_dds)
  math(EXPR _next "${_domain} + 1")
  set(_domain ${_next} PARENT_SCOPE)
endfunction()

foreach(pair IN LISTS _pairs)
  foreach(topic maneuver_request maneuver_status reference_profile attitude_telemetry heartbeat)
    poinsot_wire_test(cross ${pair} ${topic} 3)
  endforeach()
  poinsot_wire_test(late_joiner ${pair} reference_profile 3)
  poinsot_wire_test(late_joiner ${pair} maneuver_status 3)
  poinsot_wire_test(retired ${pair} maneuver_status 3)
  poinsot_wire_test(incompatible_qos ${pair} attitude_telemetry 0)
  poinsot_wire_test(burst ${pair} maneuver_request 1000)
endforeach()
if(_domain GREATER 104)
  message(FATAL_ERROR "transport tests ran out of their domain ids (60..104)")
endif()
# The operations topics (issue 13) take their wire tests from the operations domain ids (105..108): the two
# mixed-vendor pairs, where a mapping mistake would show.
set(_domain 105)
foreach(pair fastdds:cyclonedds cyclonedds:fastdds)
  foreach(topic maneuver_command clock)
    poinsot_wire_test(cross ${pair} ${topic} 3)
  endforeach()
endforeach()
if(_domain GREATER 109)
  message(FATAL_ERROR "operations wire tests ran out of their domain ids (105..108)")
endif()
# Topics added after the range above filled up (60..99 for the five topics; 100..104 left for one more): their wire
# round trips use ids from the range of the change that added them. poinsot/event (issue 13): 131..134.
set(_domain_before_event ${_domain})
set(_domain 131)
foreach(pair IN LISTS _pairs)
  poinsot_wire_test(cross ${pair} event 3)
endforeach()
set(_domain ${_domain_before_event})
# A reader's deletion reaches its writer at once on every pair (Fast DDS 2.9 reads a Cyclone deletion only with
# the key hash, config/cyclonedds.xml): 143..146.
set(_domain 143)
foreach(pair IN LISTS _pairs)
  poinsot_wire_test(reader_gone ${pair} maneuver_status 3)
endforeach()
set(_domain ${_domain_before_event})
# After every DDS test of the run: no Fast DDS file that the run created may be left in /dev/shm (the setup
# snapshot tells the run's files from older ones).
set(_shm_snapshot ${CMAKE_CURRENT_BINARY_DIR}/shm_before_dds_tests.txt)
add_test(NAME transport.shm_snapshot COMMAND poinsot_transport_wire_check --scenario shm_snapshot --snapshot ${_shm_snapshot})
set_tests_properties(transport.shm_snapshot PROPERTIES LABELS "transport;interop" FIXTURES_SETUP transport_dds)
add_test(NAME transport.no_shm_leftovers
         COMMAND poinsot_transport_wire_check --scenario shm_clean --snapshot ${_shm_snapshot})
set_tests_properties(transport.no_shm_leftovers PROPERTIES LABELS "transport;interop" FIXTURES_CLEANUP transport_dds)
set_tests_properties(transport.fastdds_profiles_match_table PROPERTIES FIXTURES_REQUIRED transport_dds)


# ReferenceProfile <-> solver::Profile (needs the solver).
add_executable(poinsot_profile_codec_tests test_profile_codec.cpp)
target_link_libraries(poinsot_profile_codec_tests PRIVATE poinsot::profile_codec GTest::gtest_main poinsot::warnings)
add_test(NAME transport.profile_codec COMMAND poinsot_profile_codec_tests)
set_tests_properties(transport.profile_codec PROPERTIES LABELS "unit;transport" TIMEOUT 60)
