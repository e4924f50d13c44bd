// The vehicle a profile is flown by: its inertia, the feedforward torque any profile implies, and actuator limits.
//
// Any kinematic profile (q, ω, ε) is flown by the torque M(t) = I·ε + ω × I·ω (Euler's equations, body axes).
// This header gives that torque, its energy ∫|M|² dt and its peaks for every method's profile, and the check of
// a profile against torque, rate and acceleration limits (NOTES.md §6).
//
// Contract: allocation-free, noexcept, thread-safe (pure functions of their arguments).
#pragma once

#include <Eigen/Core>

#include "poinsot/solver/error.hpp"
#include "poinsot/solver/quaternion.hpp"

namespace poinsot::solver {

class Profile;

using Mat3 = Eigen::Matrix3d;

/// A rigid body's inertia about its centre of mass, body axes [kg·m²].
struct Vehicle {
  Mat3 inertia_kg_m2 = Mat3::Identity();
};

/// Checks an inertia tensor: finite, symmetric (to 1e-9 relative), positive definite, principal moments obeying
/// the triangle inequality (each ≤ the sum of the other two, to 1e-9 relative), the smallest at least 1e-6 of the
/// largest. bad_inertia otherwise.
[[nodiscard]] Result<Vehicle> validate_vehicle(const Vehicle& vehicle) noexcept;

/// The inertia scale used to make the dynamic problem dimensionless: trace / 3 [kg·m²]. With t' = t/T and
/// I' = I/s the torque becomes M' = M·T²/s and ∫|M|² dt = (s²/T³)·∫|M'|² dt'.
[[nodiscard]] double inertia_scale_kg_m2(const Vehicle& vehicle) noexcept;

/// Feedforward torque M = I·ε + ω × I·ω [N·m] of a state in physical units.
[[nodiscard]] inline Vec3 feedforward_torque(const Mat3& inertia, const Vec3& w, const Vec3& eps) noexcept {
  return inertia * eps + w.cross(inertia * w);
}

struct TorqueSummary {
  double J_torque = 0.0;        ///< ∫0^T |M|² dt [N²·m²·s]
  Vec3 peak_axis_Nm{0, 0, 0};   ///< max over [0, T] of |M_i|, per body axis [N·m]
  Vec3 peak_axis_t_s{0, 0, 0};  ///< where each axis peaks [s]
  double peak_norm_Nm = 0.0;    ///< max over [0, T] of |M| [N·m]
  double peak_norm_t_s = 0.0;   ///< where |M| peaks [s]
};

/// Torque energy and peaks of a profile flown by a vehicle, over the whole profile: J by composite Gauss–Legendre
/// (8 nodes per panel, panels scaled to the peak rate: relative error far below 1e-10 for every law here), peaks
/// by a dense scan refined at every local maximum (see dense_max).
[[nodiscard]] TorqueSummary torque_summary(const Profile& profile, const Vehicle& vehicle) noexcept;

/// The cost a profile is judged by: ∫|M|² dt [N²·m²·s] for the vehicle. The hook `auto` uses to pick the cheapest
/// candidate when an inertia is given.
[[nodiscard]] double torque_cost(const Profile& profile, const Vehicle& vehicle) noexcept;

/// Actuator and sensor limits. A zero or negative entry means "no limit".
struct ActuatorLimits {
  Vec3 torque_Nm{0, 0, 0};    ///< per body axis, |M_i| ≤ torque_Nm[i] (needs a vehicle)
  double rate_rad_s = 0.0;    ///< |ω| ≤ rate_rad_s
  double accel_rad_s2 = 0.0;  ///< |ε| ≤ accel_rad_s2
  [[nodiscard]] bool any() const noexcept {
    return torque_Nm.maxCoeff() > 0.0 || rate_rad_s > 0.0 || accel_rad_s2 > 0.0;
  }
};

/// Non-finite entries → non_finite; torque limits without a vehicle → bad_request.
[[nodiscard]] Result<ActuatorLimits> validate_limits(const ActuatorLimits& limits, bool have_vehicle) noexcept;

/// Which limit binds (or was violated) and by how much.
enum class LimitKind { none = 0, torque_x, torque_y, torque_z, rate, accel };
[[nodiscard]] const char* to_string(LimitKind kind) noexcept;

struct LimitCheck {
  LimitKind worst = LimitKind::none;  ///< the limit with the largest peak/limit ratio
  double worst_ratio = 0.0;           ///< peak / limit of that limit (≤ 1 means every limit holds)
  double worst_peak = 0.0;            ///< its peak, in the limit's unit
  double worst_limit = 0.0;
  double worst_t_s = 0.0;  ///< where it peaks
  [[nodiscard]] bool ok() const noexcept { return worst_ratio <= 1.0; }
};

/// Checks every given limit over the whole profile: the peaks of |M_i|, |ω| and |ε| from a dense scan refined at
/// each local maximum. `vehicle` may be null when no torque limit is given.
[[nodiscard]] LimitCheck check_limits(const Profile& profile, const Vehicle* vehicle,
                                      const ActuatorLimits& limits) noexcept;

/// The check as a coded failure: limit_exceeded naming the limit, its peak and the time, or ok.
[[nodiscard]] Result<LimitCheck> enforce_limits(const Profile& profile, const Vehicle* vehicle,
                                                const ActuatorLimits& limits) noexcept;

}  // namespace poinsot::solver
