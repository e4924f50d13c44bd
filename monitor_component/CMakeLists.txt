# poinsot-monitor: follows request -> status -> profile -> telemetry, judges, writes CSV and SVG.
if(NOT TARGET poinsot::component_kit)
  add_subdirectory(${PROJECT_SOURCE_DIR}/component_kit ${CMAKE_BINARY_DIR}/component_kit)
endif()
find_package(nlohmann_json 3 REQUIRED)

add_executable(poinsot-monitor src/main.cpp src/monitor.cpp src/outputs.cpp src/svg_plot.cpp)
target_link_libraries(poinsot-monitor PRIVATE poinsot::component_kit nlohmann_json::nlohmann_json poinsot::warnings)
install(TARGETS poinsot-monitor RUNTIME DESTINATION bin)
