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
target_include_directories(poinsot_transport PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                           $<BUILD_INTERFACE:${POINSOT_ROOT}/base/include> $<INSTALL_INTERFACE:include>)
target_compile_features(poinsot_transport PUBLIC cxx_std_20)
target_compile_definitions(poinsot_transport PRIVATE POINSOT_SOURCE_CONFIG_DIR="${POINSOT_ROOT}/config")
set_target_properties(poinsot_transport PROPERTIES POSITION_INDEPENDENT_CODE ON)
# The backends' objects (and the generated types') go into this one library; their vendor libraries follow as
# link-only dependencies, so components never see a vendor header. Installed (cmake/PoinsotInstall.cmake), the
# library carries the objects already and names only the vendor libraries.
target_link_libraries(poinsot_transport PRIVATE $<BUILD_INTERFACE:poinsot::warnings>
  $<BUILD_INTERFACE:poinsot_transport_fastdds> $<BUILD_INTERFACE:poinsot_fastdds_types>
  $<BUILD_INTERFACE:poinsot_transport_cyclonedds> $<BUILD_INTERFACE:poinsot_cyclone_types>)
target_link_libraries(poinsot_transport INTERFACE
  $<INSTALL_INTERFACE:fastrtps> $<INSTALL_INTERFACE:fastcdr> $<INSTALL_INTERFACE:CycloneDDS::ddsc> ${CMAKE_DL_LIBS})
set_target_properties(poinsot_transport PROPERTIES EXPORT_NAME transport)

# ReferenceProfile <-> poinsot::solver::Profile. Separate so the transport builds while the solver is being written.
add_library(poinsot_profile_codec STATIC src/profile_codec.cpp)
add_library(poinsot::profile_codec ALIAS poinsot_profile_codec)
target_link_libraries(poinsot_profile_codec PUBLIC poinsot::transport poinsot::solver
                      PRIVATE $<BUILD_INTERFACE:poinsot::warnings>)
set_target_properties(poinsot_profile_codec PROPERTIES EXPORT_NAME profile_codec)
