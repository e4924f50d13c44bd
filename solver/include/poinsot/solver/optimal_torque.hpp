// The optimum of the dynamic problem (NOTES.md §6): minimise ∫|M|² dt subject to 2Λ' = Λ∘ω and Euler's
// equations I·ω' + ω × Iω = M, with the kinematic problem's boundary conditions (either sign of ΛT).
//
// Shooting on the six unknowns M(0), μ(0) (body axes at t = 0); conditions vect(Λ(1) ∘ Λ̃T) = 0 and ω(1) = ωT.
// Newton with line search, the Jacobian from forward-mode derivatives carried through the same Taylor steps.
// Seeds: the kinematic optimum (solve_optimal) turned into the dynamic costates it implies (exact for I = k·E),
// then, when that fails or lands on an extremal costing more than the kinematic optimum flown by the same body,
// multiple shooting seeded by the kinematic optimum's whole trajectory (the torque and costate it implies at every
// node), continuation in the inertia from the sphere of the same trace to I by multiple shooting and then by
// single shooting, and continuation in the boundary conditions; multiple-shooting solutions are polished by single
// shooting. Every extremal found is checked by an independent RK4 integration of the kinematics and Euler's
// equations driven by the law's torque; the lowest ∫|M|² is returned. Inertia and time dimensionless
// (inertia / (trace/3), t / T).
#pragma once

#include "poinsot/solver/error.hpp"
#include "poinsot/solver/maneuver_spec.hpp"
#include "poinsot/solver/optimal.hpp"
#include "poinsot/solver/torque_law.hpp"

namespace poinsot::solver {

struct OptimalTorqueOptions {
  int max_newton_iterations = 40;   ///< per seed and per continuation step
  int max_continuation_steps = 48;  ///< along the inertia homotopy
  /// Taylor steps of the shooting integrator over the whole call (residuals and Jacobians, every seed, line-search
  /// trial and continuation step; a multiple-shooting step carrying derivatives along a whole state counts 2, its
  /// cost): the deterministic work budget; spent → iteration_limit. The kinematic seed has its own
  /// (kinematic.max_taylor_steps). Measured on sweeps: docs/dynamics.md.
  long max_taylor_steps = 120000;
  /// Last-resort wall-clock guard for the whole call (kinematic seed included); expired → time_budget. Far above
  /// what max_taylor_steps takes on an idle machine: results do not depend on load below it.
  double time_budget_s = 10.0;
  double residual_tolerance = 1e-11;  ///< max-norm of the six terminal residuals at convergence
  double verify_tolerance = 1e-9;     ///< independent check: terminal residuals accepted
  OptimalOptions kinematic{};         ///< for the kinematic optimum that seeds the search
};

struct OptimalTorqueReport {
  int newton_iterations = 0;
  int seeds_tried = 0;
  int extremals_found = 0;
  int continuation_steps = 0;
  int multiple_shooting_seeds = 0;     ///< seeds solved by multiple shooting from the kinematic trajectory
  double residual = 0.0;               ///< Newton's terminal residual of the returned extremal (max-norm)
  double check_residual = 0.0;         ///< the independent check's terminal residual
  double kinematic_torque_cost = 0.0;  ///< ∫|M|² of the kinematic optimum flown by the same body (dimensionless)
  long taylor_steps = 0;               ///< Taylor steps spent (the deterministic work measure)
};

/// The dynamic optimum, or a coded error (no_convergence, time_budget, verification_failed, ...).
/// inertia_nd: symmetric positive definite, dimensionless. Allocation-free.
[[nodiscard]] Result<TorqueLaw> solve_optimal_torque(const BoundaryConditions& bc, const Mat3& inertia_nd,
                                                     const OptimalTorqueOptions& opt = {},
                                                     OptimalTorqueReport* report = nullptr) noexcept;

struct DynamicCheck {
  double attitude = 0.0;  ///< |vect(Λ(1) ∘ Λ̃T)| of the integrated attitude
  double wT = 0.0;        ///< |ω(1) − ωT| of the integrated rate
  double w0 = 0.0;        ///< |ω_law(0) − ω0|
  int steps = 0;
  [[nodiscard]] double max() const noexcept;
};

/// Independent check: RK4 with Richardson extrapolation (60 steps per radian of peak rate, at least 128) of
/// 2Λ' = Λ∘ω and
/// I·ω' = M(t) − ω × Iω from (Λ0, ω0) with M(t) from the law only, compared with ΛT, ωT. Allocation-free.
[[nodiscard]] DynamicCheck check_dynamics(const TorqueLaw& law, const BoundaryConditions& bc) noexcept;

}  // namespace poinsot::solver
