# poinsot-planner: requests in, validated and solved, profile and exactly one status out per request.
if(NOT TARGET poinsot::component_kit)
  add_subdirectory(${PROJECT_SOURCE_DIR}/component_kit ${CMAKE_BINARY_DIR}/component_kit)
endif()

add_executable(poinsot-planner src/main.cpp src/planner.cpp)
target_link_libraries(poinsot-planner PRIVATE poinsot::component_kit poinsot::warnings)
install(TARGETS poinsot-planner RUNTIME DESTINATION bin)
