// The true optimum of the classical problem (§4, §6): the Pontryagin boundary-value problem solved by shooting.
//
// Unknowns ε(0) and c (6); conditions vect(Λ(1) ∘ Λ̃T) = 0 (either sign of ΛT) and ω(1) = ωT. Newton with the
// Jacobian from the variational equations; seeds from the quasi-optimal law, the eigen-axis cubic, and
// continuation in the boundary conditions; several extremals are tried and the lowest J returned.
#pragma once

#include "poinsot/solver/error.hpp"
#include "poinsot/solver/extremal_law.hpp"
#include "poinsot/solver/maneuver_spec.hpp"

namespace poinsot::solver {

struct OptimalOptions {
  int max_newton_iterations = 40;   ///< per seed
  double time_budget_s = 0.5;       ///< wall-clock budget for the whole call; exceeded → time_budget
  double residual_tolerance = 1e-11;
};

struct OptimalReport {
  int newton_iterations = 0;
  int seeds_tried = 0;
  int extremals_found = 0;
};

/// The lowest-J extremal found, or a coded failure. Allocation-free.
[[nodiscard]] Result<ExtremalLaw> solve_optimal(const BoundaryConditions& bc, const OptimalOptions& opt = {},
                                                OptimalReport* report = nullptr) noexcept;

}  // namespace poinsot::solver
