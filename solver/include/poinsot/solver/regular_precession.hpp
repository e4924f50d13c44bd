// Exact regular precession (paper §5): ω(t) = Q̃ ∘ (i1 β sin γt + i2 β cos γt + i3 γ) ∘ Q, J = β² γ².
//
// Applies only to boundary conditions that admit it, (5.13) and (5.17): the direction of ω0 and the attitudes
// fix β, γ and Q; |ω0| and ωT must then equal the values they imply.
#pragma once

#include "poinsot/solver/conical_law.hpp"
#include "poinsot/solver/error.hpp"
#include "poinsot/solver/maneuver_spec.hpp"

namespace poinsot::solver {

struct RegularPrecessionOptions {
  double tolerance = 1e-9;  ///< largest mismatch of |ω0| and ωT (dimensionless) accepted
};

/// The precession law (as a ConicalLaw), or not_applicable. Allocation-free.
[[nodiscard]] Result<ConicalLaw> solve_regular_precession(const BoundaryConditions& bc,
                                                          const RegularPrecessionOptions& opt = {}) noexcept;

/// Builds the boundary conditions of a precession from its constants (NOTES.md §3); for tests and demos.
[[nodiscard]] BoundaryConditions regular_precession_case(const Quat& q0, const Quat& Q, double beta,
                                                         double gamma) noexcept;

}  // namespace poinsot::solver
