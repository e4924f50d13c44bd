// An extremal of the dynamic problem (NOTES.md §6) in dimensionless time, with dimensionless inertia:
// minimise ∫0^1 |M|² dt subject to 2Λ' = Λ∘ω and I·ω' + ω × Iω = M. Pontryagin's principle gives
//
//   M' = I⁻¹ ((Iω) × M) − ω × M − ½ I⁻¹ μ,   μ = vect(Λ̃ ∘ c ∘ Λ)  (c constant, inertial; μ' = μ × ω)
//
// (derivation in docs/dynamics.md). The numbers (Λ0, ω0, M0, c, I) define the whole trajectory; build() integrates
// it once (order-20 Taylor series at rounding level, solver/src/torque_taylor.hpp) into knots and J, so that at(t)
// is one short Taylor step from the nearest knot. For I = E it is the kinematic extremal (ExtremalLaw) with M = ε
// and c = c_kin / 2.
//
// Contract: build() and at() are allocation-free; at() is const and thread-safe after build().
#pragma once

#include <array>

#include "poinsot/solver/conical_law.hpp"
#include "poinsot/solver/vehicle.hpp"

namespace poinsot::solver {

struct TorqueState {
  Quat q{1.0, 0.0, 0.0, 0.0};
  Vec3 w{0.0, 0.0, 0.0};
  Vec3 M{0.0, 0.0, 0.0};   ///< torque (dimensionless)
  Vec3 mu{0.0, 0.0, 0.0};  ///< attitude costate in body axes
};

/// The compact form for transport: [λ0 (4), ω0 (3), M0 (3), c (3), I11, I22, I33, I12, I13, I23] (19 numbers,
/// dimensionless; the physical inertia is I·scale, M_phys = M·scale/T²).
struct TorqueLawParameters {
  static constexpr std::size_t kCount = 19;
  std::array<double, kCount> values{};
};

struct TorqueLaw {
  static constexpr int kKnots = 65;  ///< knots at t_k = k/64

  Quat q0{1.0, 0.0, 0.0, 0.0};
  Vec3 w0{0.0, 0.0, 0.0};
  Vec3 M0{0.0, 0.0, 0.0};           ///< M(0)
  Vec3 c{0.0, 0.0, 0.0};            ///< constant attitude costate (inertial)
  Mat3 inertia = Mat3::Identity();  ///< dimensionless (physical / scale), symmetric positive definite
  double scale_kg_m2 = 1.0;         ///< inertia scale: I_phys = inertia · scale_kg_m2

  std::array<TorqueState, kKnots> knots{};  ///< filled by build()
  double J = 0.0;                           ///< ∫0^1 |M|² dt (dimensionless), from the series, filled by build()

  /// Integrates from t = 0 to 1, fills the knots and J. False if the trajectory could not be integrated.
  bool build() noexcept;
  [[nodiscard]] TorqueState state(double t) const noexcept;
  [[nodiscard]] KinematicState at(double t) const noexcept;
  [[nodiscard]] double cost() const noexcept { return J; }

  [[nodiscard]] TorqueLawParameters parameters() const noexcept;
  /// Rebuilds (and build()s) a law; false if the numbers are not finite or the inertia not positive definite.
  static bool from_parameters(const TorqueLawParameters& p, double scale_kg_m2, TorqueLaw& out) noexcept;
};

/// ω' of Euler's equations, I⁻¹ (M − ω × Iω) (any consistent units).
[[nodiscard]] inline Vec3 euler_rate(const Mat3& I, const Mat3& Iinv, const Vec3& w, const Vec3& M) noexcept {
  return Iinv * (M - w.cross(I * w));
}

}  // namespace poinsot::solver
