// The shortest feasible T (solve_min_T, declared in solver.hpp).
//
// Feasibility need not be monotonic in T: with non-zero end rates the profile's peaks first fall and then rise
// again as T grows (the boundary rates must be held over a longer manoeuvre, and the rotation it makes grows with
// T). So the search scans T upward from far below on a geometric grid, takes the first feasible grid point, and
// bisects between it and the infeasible point below it. Every T tried is a full solve() with its independent
// verification and the limit check over the whole profile.
#include <algorithm>
#include <cmath>
#include <utility>

#include "poinsot/solver/solver.hpp"

namespace poinsot::solver {
namespace {

constexpr int kMaxScanPoints = 200;  // with the default ratio 1.15 and span 1e-6, ≈ 99 points cover the range
constexpr int kMaxBisections = 40;
constexpr int kMaxHalvings = 60;

struct Trial {
  bool solved = false;
  bool feasible = false;
  LimitCheck check{};
};

}  // namespace

// Result's accessors are reached only after ok(), so the std::get inside them cannot throw; the analysis cannot
// see that through the lambda and the loops.
// NOLINTNEXTLINE(bugprone-exception-escape)
Result<MinTResult> solve_min_T(const ManeuverSpec& raw, const SolveOptions& options, const MinTOptions& m) noexcept {
  if (!(std::isfinite(m.T_max_s) && m.T_max_s > 0.0)) {
    return Error(ErrorCode::bad_duration, "T_max_s must be finite and > 0, got %g", m.T_max_s);
  }
  if (!raw.actuator_limits.any()) {
    return Error(ErrorCode::bad_request, "\"T_s\": \"min\" needs at least one limit");
  }
  // Validate once at T_max: bad input is rejected as such, not reported as infeasibility.
  ManeuverSpec probe = raw;
  probe.T_s = std::min(m.T_max_s, options.limits.max_T_s);
  const double rate = std::max(raw.w0_rad_s.norm(), raw.wT_rad_s.norm());
  if (rate > 0.0) probe.T_s = std::min(probe.T_s, options.limits.max_rate_times_T_rad / rate);
  const Result<ManeuverSpec> spec = validate(probe, options.limits);
  if (!spec.ok()) return spec.error();
  const ActuatorLimits& limits = spec->actuator_limits;
  const Vehicle* vehicle = spec->vehicle ? &*spec->vehicle : nullptr;
  const double T_hi = spec->T_s;

  if (limits.rate_rad_s > 0.0 && rate > limits.rate_rad_s) {
    return Error(ErrorCode::limit_exceeded, "a boundary rate (%.6g rad/s) exceeds rate_rad_s = %.6g at any T", rate,
                 limits.rate_rad_s);
  }

  // Solved without limits, checked here: the check's numbers are needed, not only its verdict.
  ManeuverSpec base = spec.value();
  base.actuator_limits = {};
  int solves = 0;
  Error last_error(ErrorCode::limit_exceeded, "no T tried");
  auto attempt = [&](double T, Trial& trial) -> Result<VerifiedProfile> {
    ManeuverSpec s = base;
    s.T_s = T;
    ++solves;
    Result<VerifiedProfile> p = solve(s, options);
    trial = {};
    if (!p.ok()) {
      last_error = p.error();
      return p;
    }
    trial.solved = true;
    trial.check = check_limits(p.value(), vehicle, limits);
    trial.feasible = trial.check.ok();
    return p;
  };

  const double T_lo = T_hi * std::clamp(m.scan_span, 1e-12, 1.0);
  const double ratio = std::max(1.001, m.scan_ratio);
  double lo = 0.0, hi = 0.0;
  Trial lo_trial{}, hi_trial{};
  bool found = false;
  double T = T_lo;
  for (int i = 0; i < kMaxScanPoints && !found; ++i) {
    Trial t;
    (void)attempt(T, t);
    if (t.feasible) {
      hi = T;
      hi_trial = t;
      found = true;
      break;
    }
    lo = T;
    lo_trial = t;
    if (T >= T_hi) break;
    T = std::min(T_hi, T * ratio);
  }
  if (!found) {
    if (lo_trial.solved) {
      return Error(ErrorCode::limit_exceeded,
                   "no T <= %.6g s meets the limits: at T = %.6g s %s peaks at %.6g (limit %.6g)", T_hi, lo,
                   to_string(lo_trial.check.worst), lo_trial.check.worst_peak, lo_trial.check.worst_limit);
    }
    return Error(ErrorCode::limit_exceeded, "no T <= %.6g s meets the limits; the last solve failed: %.100s", T_hi,
                 last_error.message().data());
  }
  // Feasible at the very first point: halve until a T fails (the rates and accelerations grow as 1/T and 1/T²).
  for (int i = 0; i < kMaxHalvings && lo == 0.0; ++i) {
    Trial t;
    const double T_try = 0.5 * hi;
    (void)attempt(T_try, t);
    if (t.feasible) {
      hi = T_try;
      hi_trial = t;
    } else {
      lo = T_try;
      lo_trial = t;
    }
  }
  if (lo == 0.0) return Error(ErrorCode::limit_exceeded, "the limits hold at every T down to %.6g s", hi);
  for (int i = 0; i < kMaxBisections && (hi - lo) > m.relative_tolerance * 0.5 * hi; ++i) {
    const double mid = std::sqrt(lo * hi);
    Trial t;
    (void)attempt(mid, t);
    if (t.feasible) {
      hi = mid;
      hi_trial = t;
    } else {
      lo = mid;
      lo_trial = t;
    }
  }
  Trial t;
  Result<VerifiedProfile> p = attempt(hi, t);
  if (!p.ok() || !t.feasible) return Error(ErrorCode::limit_exceeded, "the minimum-T profile could not be rebuilt");
  const LimitKind binding = lo_trial.solved ? lo_trial.check.worst : hi_trial.check.worst;
  return MinTResult{std::move(p).value(), binding, t.check, solves};
}

}  // namespace poinsot::solver
