cmake_minimum_required(VERSION 3.25)
project(Poinsot VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "Energy-optimal spacecraft attitude manoeuvre planning")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# install() rules that name no component belong to the runtime package (cmake/PoinsotInstall.cmake).
set(CMAKE_INSTALL_DEFAULT_COMPONENT_NAME runtime)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(POINSOT_WERROR "Treat compiler warnings as errors" OFF)
option(POINSOT_BUILD_TESTS "Build the tests" ON)
option(POINSOT_BUILD_BENCH "Build the benchmarks" ON)
option(POINSOT_BUILD_TRANSPORT "Build the DDS transports and the components" ON)
option(POINSOT_BUILD_FUZZ "Build the libFuzzer targets in fuzz/ (clang only; see fuzz/run.sh)" OFF)

# Warnings for the project's own code only (generated DDS code gets its own, laxer flags).
add_library(poinsot_warnings INTERFACE)
target_compile_options(poinsot_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion
                       $<$<BOOL:${POINSOT_WERROR}>:-Werror>)
add_library(poinsot::warnings ALIAS poinsot_warnings)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)

add_subdirectory(solver)

if(POINSOT_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
endif()

if(POINSOT_BUILD_TRANSPORT AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/transport/CMakeLists.txt)
  add_subdirectory(transport)
  add_subdirectory(client)
endif()
add_subdirectory(tools)
if(POINSOT_BUILD_TRANSPORT)
  foreach(dir planner_component sim_component monitor_component)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
      add_subdirectory(${dir})
    endif()
  endforeach()
endif()

# The network variants of the DDS configuration (<build>/config/network), for the multi-host tests and the install.
include(cmake/PoinsotNetworkConfig.cmake)
if(POINSOT_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(POINSOT_BUILD_FUZZ)
  add_subdirectory(fuzz)
endif()
if(POINSOT_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()

include(cmake/PoinsotInstall.cmake)
