# poinsot-planner: requests in, validated and solved, profile and exactly one status out per request.
if(NOT TARGET poinsot::component_kit)
  add_subdirectory(${PROJECT_SOURCE_DIR}/component_kit ${CMAKE_BINARY_DIR}/component_kit)
endif()

# The component (a library, so tests can run it in-process) and its process (main: config, flags, signals).
add_library(poinsot_planner_component STATIC src/core.cpp src/planner.cpp)
target_include_directories(poinsot_planner_component PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(poinsot_planner_component PUBLIC poinsot::component_kit PRIVATE poinsot::warnings)
add_executable(poinsot-planner src/main.cpp)
target_link_libraries(poinsot-planner PRIVATE poinsot_planner_component poinsot::warnings)
install(TARGETS poinsot-planner RUNTIME DESTINATION bin)
