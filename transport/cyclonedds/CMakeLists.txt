# Cyclone DDS C types from idl/poinsot.idl, generated at build time by idlc (into this build directory, apart from
# the Fast DDS poinsot.h). Default extensibility final, as in the IDL; idlc's exit code is not trusted: the build
# fails on the missing outputs instead.
# The IDL is copied to <build>/.../cyclonedds_types/ so that idlc's BASE_DIR layout puts the output there, included
# as "cyclonedds_types/poinsot.h" (the Fast DDS poinsot.h has the same file name).
configure_file(${POINSOT_IDL} ${CMAKE_CURRENT_BINARY_DIR}/src/cyclonedds_types/poinsot.idl COPYONLY)
idlc_generate(TARGET poinsot_cyclone_idl FILES ${CMAKE_CURRENT_BINARY_DIR}/src/cyclonedds_types/poinsot.idl
              BASE_DIR ${CMAKE_CURRENT_BINARY_DIR}/src DEFAULT_EXTENSIBILITY final)

add_library(poinsot_cyclone_types OBJECT ${CMAKE_CURRENT_BINARY_DIR}/cyclonedds_types/poinsot.c)
target_include_directories(poinsot_cyclone_types SYSTEM PUBLIC ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(poinsot_cyclone_types PUBLIC CycloneDDS::ddsc)
set_target_properties(poinsot_cyclone_types PROPERTIES POSITION_INDEPENDENT_CODE ON)
add_dependencies(poinsot_cyclone_types poinsot_cyclone_idl_generate)

add_library(poinsot_transport_cyclonedds OBJECT mapping.cpp cyclonedds_security.cpp cyclonedds_backend.cpp)
target_include_directories(poinsot_transport_cyclonedds PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
                           ${POINSOT_ROOT}/transport/include ${POINSOT_ROOT}/base/include)
target_link_libraries(poinsot_transport_cyclonedds PUBLIC poinsot_cyclone_types CycloneDDS::ddsc ${CMAKE_DL_LIBS}
                      PRIVATE poinsot::warnings)
target_compile_features(poinsot_transport_cyclonedds PUBLIC cxx_std_20)
set_target_properties(poinsot_transport_cyclonedds PROPERTIES POSITION_INDEPENDENT_CODE ON)
