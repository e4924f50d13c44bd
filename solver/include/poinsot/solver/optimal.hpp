// The true optimum of the classical problem (§4, §6): the Pontryagin boundary-value problem solved by shooting.
//
// Unknowns ε(0) and c (6; internally ε(0) and p(0) = vect(Λ̃0 ∘ c ∘ Λ0), both in body axes); conditions
// vect(Λ(1) ∘ Λ̃T) = 0 (either sign of ΛT) and ω(1) = ωT. Newton with line search; the Jacobian comes from the
// variational equations, integrated with the trajectory on the same Taylor steps (dual numbers), with series cut
// loosely while the residual is above 1e-2 and to ~1e-13 near the root, where alone convergence is declared (the
// cheap far iterations are most of the speed; a seed's Newton iteration count is the same). Seeds, in order:
// the rotation-vector cubic about the eigen-axis with θ(1) = (Φ + 2πk) e (k = 0 the short way, −1 the long way,
// others extra turns), the quasi-optimal law, continuation in the boundary conditions from rest-to-rest at the same
// attitude. At slow boundary rates a seed is a point (ε(0), c) for single shooting; at fast ones (above
// multiple_shooting_rate) it is a whole trajectory (the exact-rate rotation-vector cubic, the conical law) for
// multiple shooting over a few segments, whose answer single shooting then polishes. Every extremal found is
// verified (terminal residuals, first integral p/4 + ε × ω along the path) and the lowest J is returned.
//
// The work is bounded by counts (Newton iterations per seed, Taylor steps in all), so the same request gives the
// same answer on any machine under any load; the wall-clock guard only stops a call on a machine so overloaded
// that the counts would take far longer than they do anywhere else.
#pragma once

#include "poinsot/solver/error.hpp"
#include "poinsot/solver/extremal_law.hpp"
#include "poinsot/solver/maneuver_spec.hpp"

namespace poinsot::solver {

struct OptimalOptions {
  int max_newton_iterations = 40;   ///< per seed (and per continuation step)
  int max_continuation_steps = 64;  ///< per continuation path
  /// Taylor steps of the shooting integrator over the whole call, every seed and line-search trial included:
  /// the deterministic work budget; exceeded → iteration_limit. Measured on 1000-manoeuvre sweeps (poinsot compare):
  /// see docs/accuracy.md for the steps the hardest cases take.
  long max_taylor_steps = 40000;
  /// Last-resort wall-clock guard for the whole call; exceeded → time_budget. Far above what max_taylor_steps
  /// takes on an idle machine, so it only fires when the machine is starved: results never depend on load below it.
  double time_budget_s = 10.0;
  double residual_tolerance = 1e-11;  ///< max-norm of the six terminal residuals at convergence
  double verify_tolerance = 1e-9;     ///< terminal residuals and first-integral drift accepted on the built law
  /// The long way round (Φ − 2π) is tried when its cubic-seed cost is within this factor of the short way's,
  /// and always when the short way fails. Several extremals can exist; the lowest J is returned. Measured on 3000
  /// random manoeuvres (angles to 180°, rates to 1.5): the long way won in 137, always with a cost ratio ≤ 1.05.
  double other_way_cost_ratio = 1.5;
  /// Use the quasi-optimal law as a seed, at any rate, whenever its J is below the best extremal found so far by
  /// more than 1e-9 relative (or nothing was found): the extremal next to a feasible near-optimal trajectory is at
  /// most as costly. Within 1e-9 it is that extremal (rates along the axis, where the closed form is exact).
  bool quasi_optimal_seed = true;
  /// Above this boundary rate (max |ω0|, |ωT|, rad per manoeuvre time) seeds are whole trajectories solved by
  /// multiple shooting; below it, points for single shooting (faster where single shooting is reliable).
  double multiple_shooting_rate = 2.0;
};

struct OptimalReport {
  int newton_iterations = 0;
  int seeds_tried = 0;
  int extremals_found = 0;
  int continuation_steps = 0;
  int multiple_shooting_seeds = 0;
  long taylor_steps = 0;              ///< Taylor steps spent (the deterministic work measure)
  double residual = 0.0;              ///< terminal residual of the returned extremal (max-norm)
  double first_integral_drift = 0.0;  ///< max |I(t) − I(0)| over the knots, relative to max(1, |I(0)|)
};

/// The lowest-J extremal found, or a coded failure. `closed_form`, when given, is solve_quasi_optimal's answer for
/// the same bc (its default options), which the search then does not compute again (auto has it already); the
/// result is the same either way. Allocation-free; deterministic (the same bc and options give the same bits).
[[nodiscard]] Result<ExtremalLaw> solve_optimal(const BoundaryConditions& bc, const OptimalOptions& opt = {},
                                                OptimalReport* report = nullptr,
                                                const Result<ConicalLaw>* closed_form = nullptr) noexcept;

/// Terminal residuals (vect(Λ(1) ∘ Λ̃T), ω(1) − ωT) of the extremal with unknowns ε(0) = eps0 and costate c, by
/// the shooting integrator. Exposed for tests (e.g. to check the Jacobian by differences).
struct ShootingResidual {
  bool ok = false;
  Eigen::Matrix<double, 6, 1> F = Eigen::Matrix<double, 6, 1>::Zero();
  Eigen::Matrix<double, 6, 6> dF = Eigen::Matrix<double, 6, 6>::Zero();  ///< ∂F/∂(ε(0), c)
};
[[nodiscard]] ShootingResidual shooting_residual(const BoundaryConditions& bc, const Vec3& eps0,
                                                 const Vec3& c) noexcept;

}  // namespace poinsot::solver
