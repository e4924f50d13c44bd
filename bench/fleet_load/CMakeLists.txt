# bench_fleet_load: many spacecraft at a fixed rate each against one planner, over the project's transport.
add_executable(bench_fleet_load fleet_load.cpp)
target_link_libraries(bench_fleet_load PRIVATE poinsot::client poinsot::transport CLI11::CLI11 nlohmann_json::nlohmann_json
                      poinsot::warnings)
