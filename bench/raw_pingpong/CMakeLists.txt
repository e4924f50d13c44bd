# bench_raw_pingpong: raw DDS round trips (Fast DDS and Cyclone DDS APIs used directly, no poinsot::transport) with
# the project's loopback-only configurations, as the baseline of the bus benchmark (bench/run_bus_bench.sh).
# Its IDL is generated at build time the way transport/fastdds and transport/cyclonedds generate idl/poinsot.idl;
# generated code lives in the build tree only and is compiled without the project's warning flags.
find_package(fastcdr REQUIRED)
find_package(fastrtps REQUIRED)
find_package(CycloneDDS REQUIRED)

set(_raw_idl ${CMAKE_CURRENT_SOURCE_DIR}/raw_pingpong.idl)

# Fast DDS types in <build>/.../gen/fastdds_raw/ (included as "fastdds_raw/raw_pingpong.h": the Cyclone header has
# the same file name). No -typeobject, as for the project's types. -d must exist before fastddsgen runs.
set(_gen_root ${CMAKE_CURRENT_BINARY_DIR}/gen)
set(_gen ${_gen_root}/fastdds_raw)
set(_gen_files ${_gen}/raw_pingpong.h ${_gen}/raw_pingpong.cxx ${_gen}/raw_pingpongPubSubTypes.h
               ${_gen}/raw_pingpongPubSubTypes.cxx)
add_custom_command(
  OUTPUT ${_gen_files}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${_gen}
  COMMAND fastddsgen -replace -cs -d ${_gen} ${_raw_idl}
  DEPENDS ${_raw_idl}
  COMMENT "fastddsgen ${_raw_idl}"
  VERBATIM)
add_library(bench_raw_fastdds_types OBJECT ${_gen}/raw_pingpong.cxx ${_gen}/raw_pingpongPubSubTypes.cxx)
target_include_directories(bench_raw_fastdds_types SYSTEM PUBLIC ${_gen_root})
target_link_libraries(bench_raw_fastdds_types PUBLIC fastrtps fastcdr)

# Cyclone DDS C types in <build>/.../cyclonedds_raw/ (idlc's BASE_DIR layout), default extensibility final.
configure_file(${_raw_idl} ${CMAKE_CURRENT_BINARY_DIR}/src/cyclonedds_raw/raw_pingpong.idl COPYONLY)
idlc_generate(TARGET bench_raw_cyclone_idl FILES ${CMAKE_CURRENT_BINARY_DIR}/src/cyclonedds_raw/raw_pingpong.idl
              BASE_DIR ${CMAKE_CURRENT_BINARY_DIR}/src DEFAULT_EXTENSIBILITY final)
add_library(bench_raw_cyclone_types OBJECT ${CMAKE_CURRENT_BINARY_DIR}/cyclonedds_raw/raw_pingpong.c)
target_include_directories(bench_raw_cyclone_types SYSTEM PUBLIC ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(bench_raw_cyclone_types PUBLIC CycloneDDS::ddsc)
add_dependencies(bench_raw_cyclone_types bench_raw_cyclone_idl_generate)

# poinsot_fastdds_types (the project's generated ManeuverRequest) only to measure a request's serialized size, so
# that the raw samples are exactly as large.
add_executable(bench_raw_pingpong raw_pingpong.cpp fastdds_bus.cpp cyclonedds_bus.cpp)
target_compile_definitions(bench_raw_pingpong PRIVATE POINSOT_SOURCE_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config")
target_link_libraries(bench_raw_pingpong PRIVATE bench_raw_fastdds_types bench_raw_cyclone_types
                      poinsot_fastdds_types CLI11::CLI11 nlohmann_json::nlohmann_json poinsot::warnings)
