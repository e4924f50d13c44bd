# Deployment: `cmake --install` puts the binaries (each target installs itself: tools/, *_component/), the default
# configuration (share/poinsot/config) and a CMake package, so another project can
#   find_package(Poinsot 0.1 REQUIRED)
#   target_link_libraries(app PRIVATE poinsot::solver)
# Only the solver is exported: it is the part meant for reuse (Eigen only); the transport and components are
# deployed as executables. Included at the end of the top-level CMakeLists.txt.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(POINSOT_CMAKE_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/Poinsot)

install(TARGETS poinsot_solver EXPORT PoinsotTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/solver/include/poinsot DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
        FILES_MATCHING PATTERN "*.hpp")
# poinsot/result.hpp, the result template the solver's headers use (header-only, shared with the transport).
install(FILES ${PROJECT_SOURCE_DIR}/base/include/poinsot/result.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/poinsot)
install(EXPORT PoinsotTargets NAMESPACE poinsot:: DESTINATION ${POINSOT_CMAKE_INSTALL_DIR})

configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/PoinsotConfig.cmake.in
                              ${CMAKE_CURRENT_BINARY_DIR}/PoinsotConfig.cmake
                              INSTALL_DESTINATION ${POINSOT_CMAKE_INSTALL_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/PoinsotConfigVersion.cmake
                                 VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/PoinsotConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/PoinsotConfigVersion.cmake
        DESTINATION ${POINSOT_CMAKE_INSTALL_DIR})

# The defaults the components and the transport load (loopback-only DDS XML, component YAML). Components look here
# when the source tree's config/ is absent (poinsot::component_kit, config_dir()).
install(DIRECTORY ${PROJECT_SOURCE_DIR}/config/ DESTINATION ${CMAKE_INSTALL_DATADIR}/poinsot/config
        FILES_MATCHING PATTERN "*.xml" PATTERN "*.yaml" PATTERN "*.jsonl")
