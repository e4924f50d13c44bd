# poinsot-monitor: follows request -> status -> profile -> telemetry, judges, writes CSV and SVG.
if(NOT TARGET poinsot::component_kit)
  add_subdirectory(${PROJECT_SOURCE_DIR}/component_kit ${CMAKE_BINARY_DIR}/component_kit)
endif()
find_package(nlohmann_json 3 REQUIRED)

# The component (a library, so tests can run it in-process) and its process (main: config, flags, signals).
add_library(poinsot_monitor_component STATIC src/judge.cpp src/monitor.cpp src/outputs.cpp src/svg_plot.cpp)
target_include_directories(poinsot_monitor_component PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(poinsot_monitor_component PUBLIC poinsot::component_kit nlohmann_json::nlohmann_json
                      PRIVATE poinsot::warnings)
add_executable(poinsot-monitor src/main.cpp)
target_link_libraries(poinsot-monitor PRIVATE poinsot_monitor_component poinsot::warnings)
install(TARGETS poinsot-monitor RUNTIME DESTINATION bin)
