// The paper's quasi-optimal law (§7–8): the generalised conical motion whose 9 constants c1..c5, c7, c8, α1, α2
// (c6 = 0) satisfy the 9 boundary equations (7.13)–(7.15).
//
// For fixed (α1, α2) seven of the equations are solved in closed form (end values and slopes of B and Γ, and a
// z-y-z decomposition of N = Q ∘ Λ̃0 ∘ ΛT ∘ Q̃); two consistency equations in (α1, α2) remain. Their roots are
// found by Newton from a bounded set of seeds; every root is expanded over the discrete branches (windings of Γ,
// sign of B, ±ΛT) and the lowest J is returned. Where ω0 or ωT vanishes the roots form a family and J is minimised
// over it.
#pragma once

#include "poinsot/solver/conical_law.hpp"
#include "poinsot/solver/error.hpp"
#include "poinsot/solver/maneuver_spec.hpp"

namespace poinsot::solver {

struct QuasiOptimalOptions {
  int max_newton_iterations = 30;  ///< per seed
  /// Newton starts before giving up (no_root); at most 32 are available. While the roots found are odd in number
  /// (roots come in pairs, so one was missed) every available seed is used.
  int max_seeds = 12;
  int roots_wanted = 2;               ///< stop seeding once this many distinct roots are found (≤ 0: use every seed)
  int min_seeds = 5;                  ///< ... but not before this many seeds were tried (a few cases have 4 roots)
  double residual_tolerance = 1e-12;  ///< on the consistency residuals, relative to 1 + |ω0| + |ωT|
  int family_starts = 3;              ///< degenerate case: roots from which J is minimised along the family
};

struct QuasiOptimalReport {
  int roots_found = 0;  ///< distinct (α1, α2) roots
  int residual_evaluations = 0;
  int newton_iterations = 0;  ///< summed over seeds (each costs a Jacobian and a line search)
  int seeds_tried = 0;
  bool family = false;  ///< degenerate case: J minimised over a family of roots
};

/// The lowest-J root, or no_root. Allocation-free.
[[nodiscard]] Result<ConicalLaw> solve_quasi_optimal(const BoundaryConditions& bc, const QuasiOptimalOptions& opt = {},
                                                     QuasiOptimalReport* report = nullptr) noexcept;

}  // namespace poinsot::solver
