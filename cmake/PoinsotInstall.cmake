# Deployment (docs/deploy.md): what `cmake --install` puts where, the CMake package, and the Debian packages
# `cpack -G DEB` makes from the build folder. Included at the end of the top-level CMakeLists.txt.
#
#   <prefix>/bin                      poinsot, poinsot-planner, poinsot-sim, poinsot-monitor   (each target's own rule)
#   <prefix>/lib                      libpoinsot_solver, libpoinsot_transport, libpoinsot_profile_codec
#                                     (+ libpoinsot_client once that target exists)
#   <prefix>/include/poinsot          the public headers of those libraries
#   <prefix>/lib/cmake/Poinsot        find_package(Poinsot [COMPONENTS solver transport client])
#   <prefix>/share/poinsot/idl        poinsot.idl (what other DDS programs need to talk to Poinsot)
#   <prefix>/etc/poinsot              component YAML, loopback-only vendor XML, network/ variants, security/ templates
#                                     (/etc/poinsot when the prefix is /usr, the Debian packages' prefix)
#   <prefix>/lib/systemd/system       poinsot-{planner,sim,monitor}@.service
#
# Install components: "runtime" (executables, configuration, units, IDL; the default for rules that name none,
# set in the top-level CMakeLists.txt) and "dev" (libraries, headers, CMake package). cpack makes one Debian package
# of each: poinsot and poinsot-dev.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(POINSOT_CMAKE_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/Poinsot)

# Only the build tree sees the warning flags ($<BUILD_INTERFACE:...> at each use); the interface target itself is
# exported because static libraries carry their private link items as $<LINK_ONLY:...>.
set_target_properties(poinsot_warnings PROPERTIES EXPORT_NAME warnings)
install(TARGETS poinsot_solver poinsot_warnings EXPORT PoinsotSolverTargets COMPONENT dev
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/solver/include/poinsot DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT dev
        FILES_MATCHING PATTERN "*.hpp")
# poinsot/result.hpp, the result template the solver's headers use (header-only, shared with the transport).
install(FILES ${PROJECT_SOURCE_DIR}/base/include/poinsot/result.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/poinsot
        COMPONENT dev)
install(EXPORT PoinsotSolverTargets NAMESPACE poinsot:: DESTINATION ${POINSOT_CMAKE_INSTALL_DIR} COMPONENT dev)
set(POINSOT_INSTALLED_COMPONENTS solver)

if(TARGET poinsot_transport)
  # The static library holds the generated types and both backends' objects; consumers link the vendor libraries.
  install(TARGETS poinsot_transport poinsot_profile_codec EXPORT PoinsotTransportTargets COMPONENT dev
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/transport/include/poinsot DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
          COMPONENT dev FILES_MATCHING PATTERN "*.hpp")
  install(EXPORT PoinsotTransportTargets NAMESPACE poinsot:: DESTINATION ${POINSOT_CMAKE_INSTALL_DIR} COMPONENT dev)
  list(APPEND POINSOT_INSTALLED_COMPONENTS transport)
endif()

# poinsot::client (client/, the requester side as a library) is exported when the target exists. Its include
# directory is set here in build/install form so that the export does not depend on how client/CMakeLists.txt
# spells it (checked at generate time against a stand-in client/ shaped like the one being written; the real one
# not built here).
if(TARGET poinsot_client)
  set_property(TARGET poinsot_client PROPERTY INTERFACE_INCLUDE_DIRECTORIES
               $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/client/include> $<INSTALL_INTERFACE:include>)
  set_property(TARGET poinsot_client PROPERTY EXPORT_NAME client)
  install(TARGETS poinsot_client EXPORT PoinsotClientTargets COMPONENT dev
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/client/include/poinsot DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
          COMPONENT dev FILES_MATCHING PATTERN "*.hpp")
  install(EXPORT PoinsotClientTargets NAMESPACE poinsot:: DESTINATION ${POINSOT_CMAKE_INSTALL_DIR} COMPONENT dev)
  list(APPEND POINSOT_INSTALLED_COMPONENTS client)
endif()

configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/PoinsotConfig.cmake.in
                              ${CMAKE_CURRENT_BINARY_DIR}/PoinsotConfig.cmake
                              INSTALL_DESTINATION ${POINSOT_CMAKE_INSTALL_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/PoinsotConfigVersion.cmake
                                 VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/PoinsotConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/PoinsotConfigVersion.cmake
        DESTINATION ${POINSOT_CMAKE_INSTALL_DIR} COMPONENT dev)

install(FILES ${PROJECT_SOURCE_DIR}/idl/poinsot.idl DESTINATION ${CMAKE_INSTALL_DATADIR}/poinsot/idl
        COMPONENT runtime)
install(FILES ${PROJECT_SOURCE_DIR}/config/demo_maneuver.jsonl DESTINATION ${CMAKE_INSTALL_DATADIR}/poinsot
        COMPONENT runtime)
install(FILES ${PROJECT_SOURCE_DIR}/docs/deploy.md DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/poinsot COMPONENT runtime)

# Configuration: the tree the components read (transport::default_config_dir() finds it next to bin/), made in the
# build tree first (config/ as it is, plus the network variants cmake/PoinsotNetworkConfig.cmake generated).
# The destination is chosen at install time, because cpack installs with its own prefix (/usr): prefix /usr gives
# /etc/poinsot, any other prefix <prefix>/etc/poinsot, the same rule as the lookup.
install(CODE "
  if(CMAKE_INSTALL_PREFIX STREQUAL \"/usr\")
    set(_poinsot_etc /etc/poinsot)
  else()
    set(_poinsot_etc \"\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_SYSCONFDIR}/poinsot\")
  endif()
  file(INSTALL DESTINATION \"\${_poinsot_etc}\" TYPE DIRECTORY FILES \"${PROJECT_SOURCE_DIR}/config/\"
       FILES_MATCHING PATTERN \"*.xml\" PATTERN \"*.yaml\" PATTERN network EXCLUDE)
  file(INSTALL DESTINATION \"\${_poinsot_etc}\" TYPE DIRECTORY FILES \"${POINSOT_NETWORK_CONFIG_DIR}\")
" COMPONENT runtime)

# systemd units: one template per component; the instance names the YAML file (poinsot-planner@planner.service
# runs with <etc>/poinsot/planner.yaml). Paths are filled in at install time for the same reason as above.
set(POINSOT_UNIT_TEMPLATE ${PROJECT_SOURCE_DIR}/packaging/systemd/poinsot-component@.service.in)
install(CODE "
  if(CMAKE_INSTALL_PREFIX STREQUAL \"/usr\")
    set(POINSOT_ETC_DIR /etc/poinsot)
  else()
    set(POINSOT_ETC_DIR \"\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_SYSCONFDIR}/poinsot\")
  endif()
  set(POINSOT_BIN_DIR \"\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_BINDIR}\")
  set(POINSOT_DOC_DIR \"\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_DATADIR}/doc/poinsot\")
  foreach(POINSOT_COMPONENT planner sim monitor)
    configure_file(\"${POINSOT_UNIT_TEMPLATE}\"
                   \"${CMAKE_CURRENT_BINARY_DIR}/systemd/poinsot-\${POINSOT_COMPONENT}@.service\" @ONLY)
    file(INSTALL DESTINATION \"\${CMAKE_INSTALL_PREFIX}/lib/systemd/system\" TYPE FILE
         FILES \"${CMAKE_CURRENT_BINARY_DIR}/systemd/poinsot-\${POINSOT_COMPONENT}@.service\")
  endforeach()
" COMPONENT runtime)

# Debian packages. Runtime dependencies come from dpkg-shlibdeps (the exact Debian 12 library packages the
# executables link: libfastrtps2.9, libfastcdr1, libddsc0debian, libspdlog1.10-fmt9 (provided by libspdlog1.10),
# libyaml-cpp0.7, ...); the
# development package names the -dev packages a consumer of the CMake package needs.
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME poinsot)
set(CPACK_PACKAGE_VENDOR "Poinsot project")
set(CPACK_PACKAGE_CONTACT "Poinsot maintainers <poinsot@invalid>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_INSTALL_PREFIX /usr)  # with CPACK_SET_DESTDIR the install step runs with this prefix
set(CPACK_SET_DESTDIR ON)  # the absolute /etc/poinsot destination lands in the package, not on this machine
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_STRIP_FILES ON)  # RelWithDebInfo binaries: 46 MB package unstripped
set(CPACK_COMPONENTS_ALL runtime dev)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_RUNTIME_PACKAGE_NAME poinsot)
set(CPACK_DEBIAN_RUNTIME_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_RUNTIME_PACKAGE_DEPENDS "")
set(CPACK_DEBIAN_RUNTIME_PACKAGE_SUGGESTS "fastdds-tools, cyclonedds-tools, openssl")
set(CPACK_DEBIAN_DEV_PACKAGE_NAME poinsot-dev)
set(CPACK_DEBIAN_DEV_PACKAGE_SECTION libdevel)
set(CPACK_DEBIAN_DEV_PACKAGE_DEPENDS
    "poinsot (= ${PROJECT_VERSION}), libeigen3-dev (>= 3.4), libfastrtps-dev (>= 2.9), libfastrtps-dev (<< 2.10), libfastcdr-dev, cyclonedds-dev (>= 0.10), cyclonedds-dev (<< 0.11)")
# /etc/poinsot is configuration the administrator edits: conffiles, kept on upgrade.
file(GLOB_RECURSE _poinsot_conf RELATIVE ${PROJECT_SOURCE_DIR}/config CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/config/*.xml
     ${PROJECT_SOURCE_DIR}/config/*.yaml)
list(FILTER _poinsot_conf EXCLUDE REGEX "^network/")
list(TRANSFORM _poinsot_conf PREPEND /etc/poinsot/)
foreach(_f IN LISTS POINSOT_NETWORK_CONFIG_FILES)
  list(APPEND _poinsot_conf /etc/poinsot/network/${_f})
endforeach()
list(JOIN _poinsot_conf "\n" _poinsot_conf)
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/debian/conffiles "${_poinsot_conf}\n")
set(CPACK_DEBIAN_RUNTIME_PACKAGE_CONTROL_EXTRA ${CMAKE_CURRENT_BINARY_DIR}/debian/conffiles
    ${PROJECT_SOURCE_DIR}/packaging/debian/postinst)
set(CPACK_DEBIAN_RUNTIME_PACKAGE_CONTROL_STRICT_PERMISSION ON)
include(CPack)
cpack_add_component(runtime DISPLAY_NAME "executables, configuration, systemd units, IDL")
cpack_add_component(dev DISPLAY_NAME "libraries, headers, CMake package" DEPENDS runtime)
