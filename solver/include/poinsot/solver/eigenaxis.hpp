// Exact plane (eigen-axis) rotation (NOTES.md §3, [4] of the paper).
//
// Applies when ω0 and ωT both lie along the unit axis e of Λ̃0 ∘ ΛT (or are zero). Then
// Λ(t) = Λ0 ∘ exp{e θ(t)/2} with θ the cubic θ(0) = 0, θ(1) = Φ, θ'(0) = a, θ'(1) = b and
// J = 4(a² + ab + b²) − 12 Φ (a + b) + 12 Φ²; Φ − 2π (i.e. −ΛT) is also tried and the cheaper kept.
#pragma once

#include "poinsot/solver/conical_law.hpp"
#include "poinsot/solver/error.hpp"
#include "poinsot/solver/maneuver_spec.hpp"

namespace poinsot::solver {

struct EigenaxisOptions {
  /// Largest component of ω0, ωT perpendicular to e (dimensionless) still taken as "along e".
  double alignment_tolerance = 1e-9;
};

/// The eigen-axis law, or not_applicable. Allocation-free.
[[nodiscard]] Result<ConicalLaw> solve_eigenaxis(const BoundaryConditions& bc,
                                                 const EigenaxisOptions& opt = {}) noexcept;

/// J of the eigen-axis cubic for rates a, b along the axis and angle Φ (T = 1).
[[nodiscard]] double eigenaxis_cost(double a, double b, double phi) noexcept;

}  // namespace poinsot::solver
