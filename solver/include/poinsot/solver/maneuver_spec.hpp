// A manoeuvre request in physical units, its validation, and its dimensionless form (NOTES.md §1, scaling).
#pragma once

#include "poinsot/solver/error.hpp"
#include "poinsot/solver/quaternion.hpp"
#include "poinsot/solver/vehicle.hpp"

#include <optional>

namespace poinsot::solver {

/// Boundary conditions and duration in physical units. Quaternions scalar-first, body relative to inertial;
/// rates in body axes.
struct ManeuverSpec {
  Quat q0{1.0, 0.0, 0.0, 0.0};   ///< attitude at t = 0
  Vec3 w0_rad_s{0.0, 0.0, 0.0};  ///< body rate at t = 0 [rad/s]
  Quat qT{1.0, 0.0, 0.0, 0.0};   ///< attitude at t = T (qT and −qT are the same attitude)
  Vec3 wT_rad_s{0.0, 0.0, 0.0};  ///< body rate at t = T [rad/s]
  double T_s = 1.0;              ///< manoeuvre duration [s]
  /// The vehicle, when known: answers then carry the feedforward torque, and optimal_torque can be asked for.
  std::optional<Vehicle> vehicle{};
  ActuatorLimits actuator_limits{};  ///< checked over the whole profile by solve() (none by default)
};

/// Sanity bounds applied by validate(). They reject requests no spacecraft can fly and keep every iteration
/// count in the solver bounded; they are not a statement about any particular vehicle.
struct SpecLimits {
  /// |‖q‖ − 1| above this is rejected; below it q is normalised (solve() reports it as a warning). Wide enough for
  /// quaternions typed to four digits, narrow enough that a wrong one is never taken for a rounded one.
  double quaternion_norm_tolerance = 1e-3;
  double max_T_s = 1.0e6;        ///< longest manoeuvre [s]
  double max_rate_rad_s = 10.0;  ///< largest boundary rate |ω| [rad/s]
  /// Largest |ω|·T [rad], the dimensionless boundary rate: the band in which `optimal` is verified to converge
  /// (docs/accuracy.md: 100% of 1000 random manoeuvres at 15, 85% at 50, so 15 it is).
  double max_rate_times_T_rad = 15.0;
};

/// The same problem with T = 1: t' = t/T, ω' = ωT (NOTES.md §1).
struct BoundaryConditions {
  Quat q0{1.0, 0.0, 0.0, 0.0};
  Vec3 w0{0.0, 0.0, 0.0};
  Quat qT{1.0, 0.0, 0.0, 0.0};
  Vec3 wT{0.0, 0.0, 0.0};
};

/// Checks every field (finite numbers, unit quaternions, T and rates within limits) and returns the spec with
/// its quaternions normalised. Allocation-free.
[[nodiscard]] Result<ManeuverSpec> validate(const ManeuverSpec& spec, const SpecLimits& limits = {}) noexcept;

/// Dimensionless boundary conditions of a (validated) spec.
[[nodiscard]] BoundaryConditions to_dimensionless(const ManeuverSpec& spec) noexcept;

}  // namespace poinsot::solver
