#include "poinsot/solver/solver.hpp"

#include <cmath>
#include <cstdio>

namespace poinsot::solver {
namespace {

// A quaternion whose norm is off 1 by more than this was typed or rounded by a person (the paper's own 4-digit
// quaternions are off by ~1e-5); below it, by floating-point rounding alone, which deserves no warning.
constexpr double kNormWarning = 1e-9;

void note_normalisation(const ManeuverSpec& raw, SolveReport& report) noexcept {
  const std::pair<const char*, const Quat*> quats[] = {{"q0", &raw.q0}, {"qT", &raw.qT}};
  for (const auto& [name, q] : quats) {
    const double n = q->norm();
    if (std::abs(n - 1.0) > kNormWarning && report.warning_count < SolveReport::kMaxWarnings) {
      auto& w = report.warnings[static_cast<std::size_t>(report.warning_count++)];
      std::snprintf(w.data(), w.size(), "%s normalised from norm %.9g", name, n);
    }
  }
}

void note_candidate(SolveReport* report, Method method, const Result<VerifiedProfile>& r) noexcept {
  if (!report || report->candidate_count >= SolveReport::kMaxCandidates) return;
  SolveCandidate& c = report->candidates[static_cast<std::size_t>(report->candidate_count++)];
  c.method = method;
  c.ok = r.ok();
  if (r.ok()) {
    c.J_nd = r->J_nd();
  } else {
    c.code = r.error().code();
  }
}

template <class Law>
Result<VerifiedProfile> finish(Method method, const Result<Law>& law, const ManeuverSpec& spec,
                               const BoundaryConditions& bc, double tolerance) noexcept {
  if (!law.ok()) return law.error();
  return verify(Profile(method, spec.T_s, law.value()), bc, tolerance);
}

// optimal_torque needs the vehicle; the law is solved with the inertia scaled by trace/3 (vehicle.hpp).
Result<VerifiedProfile> solve_optimal_torque_profile(const ManeuverSpec& spec, const BoundaryConditions& bc,
                                                     const SolveOptions& o) noexcept {
  if (!spec.vehicle) return Error(ErrorCode::bad_request, "optimal_torque needs the vehicle's inertia_kg_m2");
  const double scale = inertia_scale_kg_m2(*spec.vehicle);
  Result<TorqueLaw> law = solve_optimal_torque(bc, spec.vehicle->inertia_kg_m2 / scale, o.optimal_torque);
  if (!law.ok()) return law.error();
  TorqueLaw l = law.value();
  l.scale_kg_m2 = scale;
  return verify(Profile(Method::optimal_torque, spec.T_s, l), bc, o.verify_tolerance);
}

Result<VerifiedProfile> solve_with(Method method, const ManeuverSpec& spec, const BoundaryConditions& bc,
                                   const SolveOptions& o) noexcept {
  const double tol = o.verify_tolerance;
  switch (method) {
    case Method::eigenaxis:
      return finish(method, solve_eigenaxis(bc, o.eigenaxis), spec, bc, tol);
    case Method::regular_precession:
      return finish(method, solve_regular_precession(bc, o.regular_precession), spec, bc, tol);
    case Method::quasi_optimal:
      return finish(method, solve_quasi_optimal(bc, o.quasi_optimal), spec, bc, tol);
    case Method::optimal: {
      const Result<ConicalLaw> closed_form = solve_quasi_optimal(bc, o.quasi_optimal);
      return finish(method, solve_optimal(bc, o.optimal, nullptr, &closed_form), spec, bc, tol);
    }
    case Method::optimal_torque:
      return solve_optimal_torque_profile(spec, bc, o);
    case Method::auto_select:
      break;
  }
  return Error(ErrorCode::unknown_method, "auto is not a concrete method");
}

}  // namespace

Result<VerifiedProfile> solve(const ManeuverSpec& raw, const SolveOptions& options, SolveReport* report) noexcept {
  if (raw.vehicle || raw.actuator_limits.any()) return solve_for_vehicle(raw, options, report);
  const Result<ManeuverSpec> spec = validate(raw, options.limits);
  if (!spec.ok()) return spec.error();
  if (report) note_normalisation(raw, *report);
  const BoundaryConditions bc = to_dimensionless(spec.value());
  if (options.method != Method::auto_select) {
    Result<VerifiedProfile> r = solve_with(options.method, spec.value(), bc, options);
    note_candidate(report, options.method, r);
    return r;
  }

  // auto: the exact cases first (they are the optimum where they apply); otherwise the closed form and the true
  // optimum seeded by it, and the cheaper of the two.
  for (Method m : {Method::eigenaxis, Method::regular_precession}) {
    Result<VerifiedProfile> r = solve_with(m, spec.value(), bc, options);
    if (r.ok()) {
      note_candidate(report, m, r);
      return r;
    }
  }
  const Result<ConicalLaw> closed_form = solve_quasi_optimal(bc, options.quasi_optimal);
  Result<VerifiedProfile> quasi =
      finish(Method::quasi_optimal, closed_form, spec.value(), bc, options.verify_tolerance);
  note_candidate(report, Method::quasi_optimal, quasi);
  Result<VerifiedProfile> opt = finish(Method::optimal, solve_optimal(bc, options.optimal, nullptr, &closed_form),
                                       spec.value(), bc, options.verify_tolerance);
  note_candidate(report, Method::optimal, opt);
  if (opt.ok() && (!quasi.ok() || opt->J_nd() <= quasi->J_nd())) return opt;
  if (quasi.ok()) return quasi;
  return Error(opt.error().code(), "no method solved it: quasi_optimal: %.80s; optimal: %.80s",
               quasi.error().message().data(), opt.error().message().data());
}

// ---- With a vehicle or limits (issue 11) ------------------------------------------------------------------------

Result<VerifiedProfile> solve_for_vehicle(const ManeuverSpec& raw, const SolveOptions& options,
                                          SolveReport* report) noexcept {
  const Result<ManeuverSpec> spec = validate(raw, options.limits);
  if (!spec.ok()) return spec.error();
  if (report) note_normalisation(raw, *report);
  const BoundaryConditions bc = to_dimensionless(spec.value());
  const Vehicle* vehicle = spec->vehicle ? &*spec->vehicle : nullptr;
  Result<VerifiedProfile> result = Error(ErrorCode::unknown_method, "no method");
  if (options.method != Method::auto_select) {
    result = solve_with(options.method, spec.value(), bc, options);
    note_candidate(report, options.method, result);
  } else if (!vehicle) {
    ManeuverSpec kinematic = spec.value();
    kinematic.actuator_limits = {};
    result = solve(kinematic, options, report);
  } else {
    // auto with an inertia: the kinematic choice and the dynamic optimum, judged by ∫|M|² (torque_cost).
    ManeuverSpec kinematic = spec.value();
    kinematic.vehicle.reset();
    kinematic.actuator_limits = {};
    result = solve(kinematic, options, report);
    Result<VerifiedProfile> dynamic = solve_with(Method::optimal_torque, spec.value(), bc, options);
    note_candidate(report, Method::optimal_torque, dynamic);
    if (dynamic.ok() &&
        (!result.ok() || torque_cost(dynamic.value(), *vehicle) <= torque_cost(result.value(), *vehicle))) {
      result = std::move(dynamic);
    }
  }
  if (!result.ok() || !spec->actuator_limits.any()) return result;
  const Result<LimitCheck> limits = enforce_limits(result.value(), vehicle, spec->actuator_limits);
  if (!limits.ok()) return limits.error();
  return result;
}

}  // namespace poinsot::solver
