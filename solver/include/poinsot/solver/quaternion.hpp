// Quaternion algebra in the paper's convention (NOTES.md §1).
//
// Quaternions are scalar-first [w, x, y, z] and represent the attitude of the body relative to the inertial frame.
// Kinematics: 2 Λ' = Λ ∘ ω with ω in body axes, "∘" the Hamilton product. Eigen's Quaterniond multiplies by the
// Hamilton rule, so it is used directly; these helpers add the paper's vocabulary (vect, scal, exp{i_k θ/2}).
//
// Contract: every function here is pure, allocation-free, thread-safe and noexcept.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>

namespace poinsot::solver {

using Vec3 = Eigen::Vector3d;
using Quat = Eigen::Quaterniond;

/// Pure quaternion (0, v).
[[nodiscard]] inline Quat pure(const Vec3& v) noexcept {
  return {0.0, v.x(), v.y(), v.z()};
}

/// Vector part of a quaternion.
[[nodiscard]] inline Vec3 vect(const Quat& q) noexcept {
  return q.vec();
}

/// Scalar part of a quaternion.
[[nodiscard]] inline double scal(const Quat& q) noexcept {
  return q.w();
}

/// exp{i_k θ/2} = cos(θ/2) + i_k sin(θ/2), k ∈ {0,1,2} for the paper's i1, i2, i3.
[[nodiscard]] Quat exp_axis(int k, double theta_rad) noexcept;

/// exp{e θ/2} for a unit axis e.
[[nodiscard]] Quat exp_unit(const Vec3& e, double theta_rad) noexcept;

/// vect(Q̃ ∘ v ∘ Q): the paper's change of frame used in (7.1), (8.6).
[[nodiscard]] Vec3 conj_sandwich(const Quat& Q, const Vec3& v) noexcept;

/// vect(Q ∘ v ∘ Q̃): the inverse of conj_sandwich.
[[nodiscard]] Vec3 sandwich(const Quat& Q, const Vec3& v) noexcept;

/// Λ' = ½ Λ ∘ ω, as the four components [w, x, y, z].
[[nodiscard]] Eigen::Vector4d kinematics_rate(const Quat& q, const Vec3& w) noexcept;

/// Quaternion from scalar-first components; no normalisation.
[[nodiscard]] inline Quat from_wxyz(const std::array<double, 4>& a) noexcept {
  return {a[0], a[1], a[2], a[3]};
}

/// Scalar-first components of a quaternion.
[[nodiscard]] inline std::array<double, 4> to_wxyz(const Quat& q) noexcept {
  return {q.w(), q.x(), q.y(), q.z()};
}

/// Sign-free attitude distance: |vect(a ∘ b̃)| = sin(angle/2) of the rotation between a and b (a, b unit).
/// Zero for a = ±b, which is the terminal condition (6.5).
[[nodiscard]] double attitude_residual(const Quat& a, const Quat& b) noexcept;

/// Rotation angle in radians between attitudes a and b, in [0, π], treating q and −q as the same attitude.
[[nodiscard]] double attitude_error_angle_rad(const Quat& a, const Quat& b) noexcept;

}  // namespace poinsot::solver
