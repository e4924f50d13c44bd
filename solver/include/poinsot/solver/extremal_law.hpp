// An extremal of the classical problem (6.1) in dimensionless time, given by its initial state and the constant
// costate vector c (inertial, c_v in the paper):
//
//   2 Λ' = Λ ∘ ω,   ω' = ε,   ε' = −p/4,   p = vect(Λ̃ ∘ c ∘ Λ)
//
// First integral: p/4 + ε × ω = const (NOTES.md §2, corrected). The 13 numbers (Λ0, ω0, ε0, c) define the whole
// trajectory; build() integrates it once (order-20 Taylor series at rounding-level tolerance, solver/src/
// extremal_taylor.hpp) into a table of knots and J, so that at(t) is one short Taylor step from the nearest knot:
// accurate to about 1e-14 and a fraction of a microsecond at ordinary rates.
//
// Contract: build() and at() are allocation-free; at() is const and thread-safe after build().
#pragma once

#include <array>

#include "poinsot/solver/conical_law.hpp"

namespace poinsot::solver {

struct ExtremalState {
  Quat q{1.0, 0.0, 0.0, 0.0};
  Vec3 w{0.0, 0.0, 0.0};
  Vec3 eps{0.0, 0.0, 0.0};
};

struct ExtremalLaw {
  static constexpr int kKnots = 65;  ///< knots at t_k = k/64

  Quat q0{1.0, 0.0, 0.0, 0.0};
  Vec3 w0{0.0, 0.0, 0.0};
  Vec3 eps0{0.0, 0.0, 0.0};  ///< ε(0)
  Vec3 c{0.0, 0.0, 0.0};     ///< constant costate vector (inertial)

  std::array<ExtremalState, kKnots> knots{};  ///< filled by build()
  double J = 0.0;                             ///< ∫0^1 |ε|² dt, filled by build()

  /// Integrates from t = 0 to 1, fills the knots and J (J exactly from the series of |ε|², not by quadrature).
  /// False if the trajectory could not be integrated (non-finite, or rates beyond any sane bound).
  bool build() noexcept;
  [[nodiscard]] KinematicState at(double t) const noexcept;
  [[nodiscard]] double cost() const noexcept { return J; }
  /// p/4 + ε × ω at a state (conserved along an extremal).
  [[nodiscard]] Vec3 first_integral(const KinematicState& s) const noexcept;
  /// The bound (4.11) on |ε|² at t: the smaller of (|c| t/4 + |ε(0)|)² and (|c| (1−t)/4 + |ε(1)|)².
  [[nodiscard]] double eps_sq_bound(double t) const noexcept;
};

/// One classical RK4 step of the extremal's equations: an independent integrator for tests.
[[nodiscard]] ExtremalState extremal_rk4_step(const ExtremalState& s, const Vec3& c, double h) noexcept;

}  // namespace poinsot::solver
