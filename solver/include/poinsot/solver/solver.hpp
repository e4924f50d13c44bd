// Poinsot's solver entry point: validate, solve with the chosen method, verify independently, return.
//
// Threading: the whole solver is re-entrant. Every call works on its arguments and its own stack (fixed-size Eigen
// types, no allocation); there is no mutable static or global state, no cache shared between calls, no random
// generator, and the wall-clock guards only read steady_clock (a guard that fires under load is a time_budget error,
// not a different answer). The one static object is quasi_optimal.cpp's seed grid, a function-local `static const`
// built once under C++'s thread-safe initialisation and only read after. So any number of threads may call solve(),
// solve_for_vehicle() and solve_min_T() at once, each with its own SolveReport; the answers are the bits of a serial
// run (tests/solver/test_reentrant.cpp, run under TSan by scripts/sanitize.sh tsan). A Profile / VerifiedProfile is a
// value: its const methods may be called from any thread.
#pragma once

#include <array>
#include <string_view>

#include "poinsot/solver/eigenaxis.hpp"
#include "poinsot/solver/error.hpp"
#include "poinsot/solver/maneuver_spec.hpp"
#include "poinsot/solver/method.hpp"
#include "poinsot/solver/optimal.hpp"
#include "poinsot/solver/optimal_torque.hpp"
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
  OptimalTorqueOptions optimal_torque{};
};

/// One method that solve() tried, and what it gave.
struct SolveCandidate {
  Method method = Method::auto_select;
  bool ok = false;
  double J_nd = 0.0;                        ///< when ok
  ErrorCode code = ErrorCode::bad_request;  ///< when not ok
};

/// What solve() did besides its answer: the methods tried (auto tries several) and warnings about the input.
/// Fixed-size, so filling it never allocates.
struct SolveReport {
  static constexpr int kMaxCandidates = 4;
  static constexpr int kMaxWarnings = 2;
  static constexpr std::size_t kWarningLength = 96;
  std::array<SolveCandidate, kMaxCandidates> candidates{};
  std::array<std::array<char, kWarningLength>, kMaxWarnings> warnings{};
  int candidate_count = 0;
  int warning_count = 0;

  [[nodiscard]] std::string_view warning(int i) const noexcept {
    return {warnings[static_cast<std::size_t>(i)].data()};
  }
};

/// Validates the spec, solves it with options.method and checks the result with check_boundary(). An ok result
/// always verified to options.verify_tolerance; anything else is a coded Error (is_rejection() tells bad input
/// from an unsolvable one). "auto": eigenaxis or regular_precession where they apply (they are the optimum);
/// otherwise both quasi_optimal and optimal (seeded by the closed form), and the lower-J verified profile.
/// `report`, when given, receives the candidates tried and the input warnings (a quaternion normalised from a norm
/// off 1 by more than rounding). Allocation-free; re-entrant (see Threading above); deterministic.
///
/// With a vehicle or actuator limits in the spec (solve_for_vehicle): optimal_torque is available, "auto" returns
/// the candidate cheapest in ∫|M|² dt (torque_cost), and a profile exceeding a limit is limit_exceeded.
[[nodiscard]] Result<VerifiedProfile> solve(const ManeuverSpec& spec, const SolveOptions& options = {},
                                            SolveReport* report = nullptr) noexcept;

/// solve() for a spec with a vehicle or limits (solve() forwards there). Allocation-free.
[[nodiscard]] Result<VerifiedProfile> solve_for_vehicle(const ManeuverSpec& spec, const SolveOptions& options,
                                                        SolveReport* report = nullptr) noexcept;

/// The shortest T for which options.method's profile meets every limit in spec.actuator_limits (spec.T_s ignored).
struct MinTOptions {
  double T_max_s = 3600.0;           ///< longest T considered
  double relative_tolerance = 1e-3;  ///< the returned T is within this of the smallest feasible T
  double scan_ratio = 1.15;          ///< geometric scan step from below (the feasible set need not be an interval)
  double scan_span = 1e-6;           ///< the scan starts at T_max·scan_span (or the rate bound's T, if smaller)
};
struct MinTResult {
  VerifiedProfile profile;
  LimitKind binding = LimitKind::none;  ///< the limit violated just below the returned T
  LimitCheck check{};                   ///< the limits at the returned T
  int solves = 0;
};
// NOLINTNEXTLINE(bugprone-exception-escape): see limits.cpp
[[nodiscard]] Result<MinTResult> solve_min_T(const ManeuverSpec& spec, const SolveOptions& options,
                                             const MinTOptions& min_T = {}) noexcept;

}  // namespace poinsot::solver
