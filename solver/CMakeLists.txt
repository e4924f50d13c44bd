# poinsot::solver — the paper's mathematics. Eigen only: no middleware, no transport, no component code.
add_library(poinsot_solver
  src/quaternion.cpp
  src/error.cpp
  src/method.cpp
  src/maneuver_spec.cpp
  src/conical_law.cpp
  src/extremal_law.cpp
  src/profile.cpp
  src/verify.cpp
  src/eigenaxis.cpp
  src/regular_precession.cpp
  src/quasi_optimal.cpp
  src/optimal.cpp
  src/solver.cpp
  src/vehicle.cpp
  src/torque_law.cpp
  src/optimal_torque.cpp
  src/limits.cpp
)
add_library(poinsot::solver ALIAS poinsot_solver)
set_target_properties(poinsot_solver PROPERTIES OUTPUT_NAME poinsot_solver EXPORT_NAME solver
                      POSITION_INDEPENDENT_CODE ON)
target_include_directories(poinsot_solver PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/../base/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(poinsot_solver PUBLIC Eigen3::Eigen PRIVATE $<BUILD_INTERFACE:poinsot::warnings>)
target_compile_features(poinsot_solver PUBLIC cxx_std_20)

# The solver must not reach middleware. Its only link dependency is Eigen (above); this check makes a stray
# include fail the configure step, so the line cannot be crossed by accident.
file(GLOB_RECURSE _solver_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.hpp ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(_f IN LISTS _solver_sources)
  file(STRINGS ${_f} _bad REGEX "^[ \t]*#[ \t]*include[ \t]*[<\"](fastdds|fastrtps|fastcdr|dds/|ddsc|cyclonedds|poinsot/transport|transport/)")
  if(_bad)
    message(FATAL_ERROR "solver/ must not include middleware or transport headers: ${_f}: ${_bad}")
  endif()
endforeach()
