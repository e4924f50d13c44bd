// Rigid-body attitude kinematics in the paper's convention: 2Λ' = Λ∘ω (ω in body axes), ω' = ε; and the rigid
// body's dynamics, Euler's equations I·ω' + ω × Iω = M (body axes).
// One fixed RK4 step with ε (or M) given as a function of time, so an open-loop profile is integrated as the exact
// ODE (evaluated at t, t+h/2, t+h), and a held feedback term is simply added by the caller's function.
//
// Contract: allocation-free, no shared state (thread-safe), noexcept.
#pragma once

#include "poinsot/solver/quaternion.hpp"
#include "poinsot/solver/vehicle.hpp"

namespace poinsot::sim {

struct State {
  solver::Quat q{1.0, 0.0, 0.0, 0.0};  ///< body relative to inertial, scalar-first
  solver::Vec3 w_rad_s{0.0, 0.0, 0.0};
};

/// Advances `s` by h seconds with ε(t) from `eps_rad_s2` (any callable double -> Vec3) and renormalises q (the
/// RK4 drift of ‖q‖ is O(h⁵) per step, far below the error reported, but a unit quaternion is a precondition of
/// every consumer).
template <class EpsFn>
[[nodiscard]] State rk4_step(const State& s, double t_s, double h_s, const EpsFn& eps_rad_s2) noexcept {
  using solver::Quat;
  using solver::Vec3;
  const auto dq = [](const Quat& q, const Vec3& w) { return solver::kinematics_rate(q, w); };
  const auto add = [](const Quat& q, const Eigen::Vector4d& d, double k) {
    return Quat(q.w() + k * d[0], q.x() + k * d[1], q.y() + k * d[2], q.z() + k * d[3]);
  };
  const Vec3 e1 = eps_rad_s2(t_s);
  const Vec3 e2 = eps_rad_s2(t_s + 0.5 * h_s);
  const Vec3 e4 = eps_rad_s2(t_s + h_s);
  const Eigen::Vector4d k1q = dq(s.q, s.w_rad_s);
  // ω' = ε(t) depends on t only, so the rate stages are ε at t, t + h/2 (twice) and t + h.
  const Quat q2 = add(s.q, k1q, 0.5 * h_s);
  const Vec3 w2 = s.w_rad_s + 0.5 * h_s * e1;
  const Eigen::Vector4d k2q = dq(q2, w2);
  const Quat q3 = add(s.q, k2q, 0.5 * h_s);
  const Vec3 w3 = s.w_rad_s + 0.5 * h_s * e2;
  const Eigen::Vector4d k3q = dq(q3, w3);
  const Quat q4 = add(s.q, k3q, h_s);
  const Vec3 w4 = s.w_rad_s + h_s * e2;
  const Eigen::Vector4d k4q = dq(q4, w4);
  State out;
  out.q = add(s.q, k1q + 2.0 * k2q + 2.0 * k3q + k4q, h_s / 6.0);
  out.q.normalize();
  out.w_rad_s = s.w_rad_s + (h_s / 6.0) * (e1 + 4.0 * e2 + e4);
  return out;
}

/// Advances `s` by h seconds with Euler's equations I·ω' + ω × Iω = M(t), M [N·m] from `torque_Nm` (any callable
/// double -> Vec3): classical RK4 on (q, ω) together, since ω' now depends on ω. Renormalises q as rk4_step does.
template <class TorqueFn>
[[nodiscard]] State rk4_rigid_step(const State& s, double t_s, double h_s, const solver::Mat3& inertia,
                                   const solver::Mat3& inertia_inv, const TorqueFn& torque_Nm) noexcept {
  using solver::Quat;
  using solver::Vec3;
  const auto dq = [](const Quat& q, const Vec3& w) { return solver::kinematics_rate(q, w); };
  const auto dw = [&](const Vec3& w, const Vec3& M) -> Vec3 { return inertia_inv * (M - w.cross(inertia * w)); };
  const auto add = [](const Quat& q, const Eigen::Vector4d& d, double k) {
    return Quat(q.w() + k * d[0], q.x() + k * d[1], q.y() + k * d[2], q.z() + k * d[3]);
  };
  const Vec3 M1 = torque_Nm(t_s);
  const Vec3 M2 = torque_Nm(t_s + 0.5 * h_s);  // stages 2 and 3 share t + h/2
  const Vec3 M4 = torque_Nm(t_s + h_s);
  const Eigen::Vector4d k1q = dq(s.q, s.w_rad_s);
  const Vec3 k1w = dw(s.w_rad_s, M1);
  const Quat q2 = add(s.q, k1q, 0.5 * h_s);
  const Vec3 w2 = s.w_rad_s + 0.5 * h_s * k1w;
  const Eigen::Vector4d k2q = dq(q2, w2);
  const Vec3 k2w = dw(w2, M2);
  const Quat q3 = add(s.q, k2q, 0.5 * h_s);
  const Vec3 w3 = s.w_rad_s + 0.5 * h_s * k2w;
  const Eigen::Vector4d k3q = dq(q3, w3);
  const Vec3 k3w = dw(w3, M2);
  const Quat q4 = add(s.q, k3q, h_s);
  const Vec3 w4 = s.w_rad_s + h_s * k3w;
  const Eigen::Vector4d k4q = dq(q4, w4);
  const Vec3 k4w = dw(w4, M4);
  State out;
  out.q = add(s.q, k1q + 2.0 * k2q + 2.0 * k3q + k4q, h_s / 6.0);
  out.q.normalize();
  out.w_rad_s = s.w_rad_s + (h_s / 6.0) * (k1w + 2.0 * k2w + 2.0 * k3w + k4w);
  return out;
}

/// Body-frame rotation vector that takes attitude q to q_ref (2·vect(q̃∘q_ref), sign chosen for the short way):
/// the error a tracking loop drives to zero. Small-angle accurate; exact direction.
[[nodiscard]] solver::Vec3 attitude_error_vector(const solver::Quat& q, const solver::Quat& q_ref) noexcept;

inline constexpr double kArcsecPerRad = 206264.80624709636;

}  // namespace poinsot::sim
