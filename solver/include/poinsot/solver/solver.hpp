// Poinsot's solver entry point: validate, solve with the chosen method, verify independently, return.
#pragma once

#include "poinsot/solver/eigenaxis.hpp"
#include "poinsot/solver/error.hpp"
#include "poinsot/solver/maneuver_spec.hpp"
#include "poinsot/solver/method.hpp"
#include "poinsot/solver/optimal.hpp"
#include "poinsot/solver/profile.hpp"
#include "poinsot/solver/quasi_optimal.hpp"
#include "poinsot/solver/regular_precession.hpp"
#include "poinsot/solver/verify.hpp"

namespace poinsot::solver {

struct SolveOptions {
  Method method = Method::auto_select;
  SpecLimits limits{};
  double verify_tolerance = 1e-9;  ///< largest dimensionless boundary residual accepted
  EigenaxisOptions eigenaxis{};
  RegularPrecessionOptions regular_precession{};
  QuasiOptimalOptions quasi_optimal{};
  OptimalOptions optimal{};
};

/// Validates the spec, solves it with options.method and checks the result with check_boundary(). An ok result
/// always verified to options.verify_tolerance; anything else is a coded Error (is_rejection() tells bad input
/// from an unsolvable one). "auto": eigenaxis or regular_precession where they apply, else quasi_optimal, else
/// optimal. Allocation-free; thread-safe (no shared state).
[[nodiscard]] Result<Profile> solve(const ManeuverSpec& spec, const SolveOptions& options = {}) noexcept;

}  // namespace poinsot::solver
