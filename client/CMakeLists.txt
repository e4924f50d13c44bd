# poinsot::client — the requester side of the planner as a library: wait for the planner, probe, re-send with the
# same id, collect one answer per id, time-outs, interrupts, security options (docs/client.md). Used by
# `poinsot request`, bench_fleet_load and the tests.
add_library(poinsot_client STATIC src/requester.cpp src/interrupts.cpp)
add_library(poinsot::client ALIAS poinsot_client)
target_include_directories(poinsot_client PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(poinsot_client PUBLIC poinsot::transport PRIVATE poinsot::warnings)
