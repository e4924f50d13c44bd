# Fast DDS types from idl/poinsot.idl, generated at build time. No -typeobject: Cyclone rejects the type
# information and a Fast participant without it crashed on meeting one with it. -d must exist before fastddsgen runs.
# Output in <build>/.../gen/fastdds_types/, included as "fastdds_types/poinsot.h": the Cyclone poinsot.h has the same
# file name, and the mapping tests need both.
set(_gen_root ${CMAKE_CURRENT_BINARY_DIR}/gen)
set(_gen ${_gen_root}/fastdds_types)
set(_gen_files ${_gen}/poinsot.h ${_gen}/poinsot.cxx ${_gen}/poinsotPubSubTypes.h ${_gen}/poinsotPubSubTypes.cxx)
add_custom_command(
  OUTPUT ${_gen_files}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${_gen}
  COMMAND fastddsgen -replace -cs -d ${_gen} ${POINSOT_IDL}
  DEPENDS ${POINSOT_IDL}
  COMMENT "fastddsgen ${POINSOT_IDL}"
  VERBATIM)

add_library(poinsot_fastdds_types OBJECT ${_gen}/poinsot.cxx ${_gen}/poinsotPubSubTypes.cxx)
target_include_directories(poinsot_fastdds_types SYSTEM PUBLIC ${_gen_root})
target_link_libraries(poinsot_fastdds_types PUBLIC fastrtps fastcdr)
set_target_properties(poinsot_fastdds_types PROPERTIES POSITION_INDEPENDENT_CODE ON)

# Our backend code: linked into poinsot_transport as objects (with the generated ones), warnings on.
add_library(poinsot_transport_fastdds OBJECT mapping.cpp fastdds_qos.cpp fastdds_security.cpp fastdds_backend.cpp)
target_include_directories(poinsot_transport_fastdds PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
                           ${POINSOT_ROOT}/transport/include ${POINSOT_ROOT}/base/include)
# Generated headers are not ours to fix: include them as system headers so -Werror applies to our code only.
target_include_directories(poinsot_transport_fastdds SYSTEM PUBLIC ${_gen_root})
target_link_libraries(poinsot_transport_fastdds PUBLIC poinsot_fastdds_types fastrtps fastcdr
                      PRIVATE poinsot::warnings)
target_compile_features(poinsot_transport_fastdds PUBLIC cxx_std_20)
set_target_properties(poinsot_transport_fastdds PROPERTIES POSITION_INDEPENDENT_CODE ON)
add_dependencies(poinsot_transport_fastdds poinsot_fastdds_types)
