# poinsot::transport — the interface components use, plus three backends built into the same library:
# fastdds/ (Fast DDS 2.9), cyclonedds/ (Cyclone DDS 0.10 C API), inproc/ (unit tests only).
# Generated DDS code lives in the build tree only and is compiled without the project's warning flags.
find_package(fastcdr REQUIRED)
find_package(fastrtps REQUIRED)
find_package(CycloneDDS REQUIRED)

# Paths from this file, not PROJECT_SOURCE_DIR, so the transport also builds inside another top-level project.
get_filename_component(POINSOT_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/.. ABSOLUTE)
set(POINSOT_ROOT ${POINSOT_ROOT} PARENT_SCOPE)
set(POINSOT_IDL ${POINSOT_ROOT}/idl/poinsot.idl)

add_subdirectory(fastdds)
add_subdirectory(cyclonedds)

add_library(poinsot_transport STATIC
  src/error.cpp
  src/messages.cpp
  src/topics.cpp
  src/participant.cpp
  src/security.cpp
  inproc/inproc_backend.cpp
)
add_library(poinsot::transport ALIAS poinsot_transport)
target_include_directories(poinsot_transport PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include ${POINSOT_ROOT}/base/include)
target_compile_features(poinsot_transport PUBLIC cxx_std_20)
target_compile_definitions(poinsot_transport PRIVATE POINSOT_SOURCE_CONFIG_DIR="${POINSOT_ROOT}/config")
set_target_properties(poinsot_transport PROPERTIES POSITION_INDEPENDENT_CODE ON)
# The backends' objects (and the generated types') go into this one library; their vendor libraries follow as
# link-only dependencies, so components never see a vendor header.
target_link_libraries(poinsot_transport PRIVATE poinsot::warnings
  poinsot_transport_fastdds poinsot_fastdds_types poinsot_transport_cyclonedds poinsot_cyclone_types)

# ReferenceProfile <-> poinsot::solver::Profile. Separate so the transport builds while the solver is being written.
add_library(poinsot_profile_codec STATIC src/profile_codec.cpp)
add_library(poinsot::profile_codec ALIAS poinsot_profile_codec)
target_link_libraries(poinsot_profile_codec PUBLIC poinsot::transport poinsot::solver PRIVATE poinsot::warnings)
