# poinsot-sim: the simulator. Profile in, 2Λ' = Λ∘ω with ω' = ε (kinematic) or Euler's equations driven by the
# profile's feedforward torque (rigid_body), by fixed-step RK4; telemetry out.
if(NOT TARGET poinsot::component_kit)
  add_subdirectory(${PROJECT_SOURCE_DIR}/component_kit ${CMAKE_BINARY_DIR}/component_kit)
endif()

add_library(poinsot_sim_core STATIC src/kinematics.cpp)
target_include_directories(poinsot_sim_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(poinsot_sim_core PUBLIC poinsot::solver PRIVATE poinsot::warnings)

# The component (a library, so tests can run it in-process) and its process (main: config, flags, signals).
add_library(poinsot_sim_component STATIC src/flight.cpp src/sim.cpp)
target_link_libraries(poinsot_sim_component PUBLIC poinsot_sim_core poinsot::component_kit PRIVATE poinsot::warnings)
add_executable(poinsot-sim src/main.cpp)
target_link_libraries(poinsot-sim PRIVATE poinsot_sim_component poinsot::warnings)
install(TARGETS poinsot-sim RUNTIME DESTINATION bin)
