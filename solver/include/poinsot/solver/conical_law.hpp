// The generalised conical motion (7.1), (7.2), (8.6) with cubic B(t), Γ(t) (8.5), in dimensionless time.
//
// One law serves three methods: quasi_optimal (the general case), eigenaxis (B ≡ 0, Γ a cubic: rotation about the
// cone axis Q̃∘i3∘Q) and regular_precession (B = βt, Γ = γt + δ).
//
//   Q = Q2 ∘ Q1,  Q1 = exp{i1 α1/2},  Q2 = exp{i2 α2/2}
//   B = −c1 t³/12 + c3 t²/4 + c5 t + c6,   Γ = −c2 t³/12 + c4 t²/4 + c7 t + c8
//   ω = Q̃ ∘ (i1 B' sin Γ + i2 B' cos Γ + i3 Γ') ∘ Q
//   Λ = Λ0 ∘ Q̃ ∘ exp{−i3 Γ(0)/2} ∘ exp{i2 (B − B(0))/2} ∘ exp{i3 Γ/2} ∘ Q
//   ε = Q̃ ∘ (i1 (u1 sin Γ + B' Γ' cos Γ) + i2 (u1 cos Γ − B' Γ' sin Γ) + i3 u2) ∘ Q,  u1 = B'', u2 = Γ''
//
// Contract: allocation-free, thread-safe (const), noexcept.
#pragma once

#include <array>

#include "poinsot/solver/quaternion.hpp"

namespace poinsot::solver {

/// Attitude, body rate and angular acceleration at one instant. Units are those of the caller: dimensionless
/// from the laws, physical (rad/s, rad/s²) from Profile::at.
struct KinematicState {
  Quat q{1.0, 0.0, 0.0, 0.0};
  Vec3 w{0.0, 0.0, 0.0};
  Vec3 eps{0.0, 0.0, 0.0};
};

struct ConicalLaw {
  Quat q0{1.0, 0.0, 0.0, 0.0};  ///< Λ0
  double alpha1 = 0.0;          ///< cone-frame angle about i1 [rad]
  double alpha2 = 0.0;          ///< cone-frame angle about i2 [rad]
  std::array<double, 8> c{};    ///< c1..c8 as c[0]..c[7] (c6 = c[5], zero for the paper's law)

  /// Q = exp{i2 α2/2} ∘ exp{i1 α1/2}.
  [[nodiscard]] Quat cone_frame() const noexcept;
  /// State at dimensionless time t (any real t; meaningful on [0, 1]).
  [[nodiscard]] KinematicState at(double t) const noexcept;
  /// |ε|² at t by (8.7): u1² + B'² Γ'² + u2².
  [[nodiscard]] double eps_sq(double t) const noexcept;
  /// J = ∫0^1 |ε|² dt, exact (the integrand is a polynomial of degree ≤ 8; 5-node Gauss–Legendre).
  [[nodiscard]] double cost() const noexcept;
  /// The bound (8.8) on u1² + u2² at t (with the typo corrected: c3² + c4²).
  [[nodiscard]] double eps_sq_bound(double t) const noexcept;
};

/// B, B', B'' and Γ, Γ', Γ'' of the cubics (8.5) at t.
struct ConicalAngles {
  double B, B1, u1, G, G1, u2;
};
/// Inline: the solver evaluates it in its innermost loops (costs, peaks, branch search).
[[nodiscard]] inline ConicalAngles conical_angles(const std::array<double, 8>& c, double t) noexcept {
  const double t2 = t * t;
  const double t3 = t2 * t;
  ConicalAngles a{};
  a.B = -c[0] * t3 / 12.0 + c[2] * t2 / 4.0 + c[4] * t + c[5];
  a.B1 = -c[0] * t2 / 4.0 + c[2] * t / 2.0 + c[4];
  a.u1 = (-c[0] * t + c[2]) / 2.0;
  a.G = -c[1] * t3 / 12.0 + c[3] * t2 / 4.0 + c[6] * t + c[7];
  a.G1 = -c[1] * t2 / 4.0 + c[3] * t / 2.0 + c[6];
  a.u2 = (-c[1] * t + c[3]) / 2.0;
  return a;
}

/// Cubic coefficients from end values and slopes on [0, 1]:
///   B(0) = 0, B(1) = B_end, B'(0) = B1_0, B'(1) = B1_end;  Γ(0) = G_0, Γ(1) = G_end, Γ'(0) = G1_0, Γ'(1) = G1_end.
/// Returns c1..c8 with c6 = 0.
[[nodiscard]] std::array<double, 8> conical_coefficients(double B_end, double B1_0, double B1_end, double G_0,
                                                         double G_end, double G1_0, double G1_end) noexcept;

/// α1, α2 and the extra rotation δ about i3 such that Q = exp{i3 δ/2} ∘ exp{i2 α2/2} ∘ exp{i1 α1/2} (up to sign).
/// A law with a general frame Q is the conical law with these α and Γ shifted by δ.
struct ConeFrameAngles {
  double alpha1, alpha2, delta;
};
[[nodiscard]] ConeFrameAngles decompose_cone_frame(const Quat& Q) noexcept;

}  // namespace poinsot::solver
