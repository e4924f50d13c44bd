# poinsot::component_kit — what every component needs besides topics: signal-driven shutdown, configuration
# (YAML file overridden by flags), logging set-up, the 1 Hz heartbeat
# (and, through poinsot::profile_codec, the ReferenceProfile <-> Profile codec).
# Pulled in by each component's CMakeLists.txt (whichever comes first), never by the top level.
find_package(yaml-cpp REQUIRED)
find_package(spdlog REQUIRED)
find_package(CLI11 REQUIRED)

add_library(poinsot_component_kit STATIC
  src/shutdown.cpp
  src/common_options.cpp
  src/heartbeat.cpp
  src/parameters.cpp
  src/lifecycle.cpp
  src/main.cpp
  src/mission_clock.cpp
  src/events.cpp
)
add_library(poinsot::component_kit ALIAS poinsot_component_kit)
target_include_directories(poinsot_component_kit PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(poinsot_component_kit
  PUBLIC poinsot::transport poinsot::profile_codec poinsot::solver yaml-cpp spdlog::spdlog CLI11::CLI11
  PRIVATE poinsot::warnings)
