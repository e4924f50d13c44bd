# The `poinsot` command line. Each subcommand is one file; those that need the DDS transport build only with it.

add_library(poinsot_tools_json STATIC json_io.cpp)
target_include_directories(poinsot_tools_json PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(poinsot_tools_json PUBLIC poinsot::solver nlohmann_json::nlohmann_json
                      PRIVATE poinsot::warnings)

add_executable(poinsot main.cpp solve.cpp)
target_link_libraries(poinsot PRIVATE poinsot_tools_json CLI11::CLI11 poinsot::warnings)

foreach(cmd compare plot)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${cmd}.cpp)
    target_sources(poinsot PRIVATE ${cmd}.cpp)
    string(TOUPPER ${cmd} _up)
    target_compile_definitions(poinsot PRIVATE POINSOT_HAVE_${_up})
  endif()
endforeach()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/compare_torque.cpp AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/compare.cpp)
  target_sources(poinsot PRIVATE compare_torque.cpp)
endif()
if(TARGET poinsot::transport AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/request.cpp)
  target_sources(poinsot PRIVATE request.cpp)
  target_compile_definitions(poinsot PRIVATE POINSOT_HAVE_REQUEST)
  target_link_libraries(poinsot PRIVATE poinsot::client poinsot::transport poinsot::profile_codec)
endif()
install(TARGETS poinsot RUNTIME DESTINATION bin)
